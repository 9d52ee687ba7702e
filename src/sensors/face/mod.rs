//! face extractor.
