//! Errors of the renderer.

/// Why rendering failed.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No wgpu adapter on any enabled backend (not even a software one).
    #[error(
        "no graphics adapter found on backends {backends} (WGPU_BACKEND={env}); on a machine without a GPU install the software Vulkan driver (apt-get install mesa-vulkan-drivers libvulkan1) or Mesa's EGL (libegl1 libegl-mesa0 libgl1-mesa-dri)"
    )]
    NoAdapter {
        /// The backends that were tried.
        backends: String,
        /// The value of WGPU_BACKEND, or "unset".
        env: String,
    },
    /// The adapter refused the device.
    #[error("could not open the graphics device: {0}")]
    Device(String),
    /// Reading the rendered image back failed.
    #[error("could not read the rendered image back: {0}")]
    Readback(String),
    /// A requested image size is out of range.
    #[error("image size {width}x{height}: each side must be in [64, {max}] px")]
    Size {
        /// Width (px).
        width: u32,
        /// Height (px).
        height: u32,
        /// Largest side the device allows (px).
        max: u32,
    },
    /// Writing the PNG failed.
    #[error("cannot write {path}: {message}")]
    Png {
        /// File path.
        path: String,
        /// Why.
        message: String,
    },
}
