//! What engage's two uses of libjpeg (the face detector's decoder, the simulated camera's
//! encoder) share: the `mozjpeg` crate reports libjpeg's fatal errors by unwinding, and the
//! panic payload carries libjpeg's message.

/// libjpeg's message from the payload of a caught libjpeg failure.
pub fn panic_message(payload: Box<dyn std::any::Any + Send>) -> String {
    payload
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "libjpeg failed".into())
}
