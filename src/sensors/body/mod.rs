//! body extractor.
