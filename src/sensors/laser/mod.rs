//! laser extractor.
