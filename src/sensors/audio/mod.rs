//! audio extractor.
