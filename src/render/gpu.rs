//! Device selection: any wgpu backend, honouring `WGPU_BACKEND`, falling back to software
//! adapters (lavapipe for Vulkan, llvmpipe through EGL for GL) on machines without a GPU.

use super::error::RenderError;

/// A wgpu device with its queue, for offscreen rendering.
pub struct Gpu {
    /// Kept alive with the device.
    pub instance: wgpu::Instance,
    /// The adapter in use.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
}

impl Gpu {
    /// Opens a device without a window: a hardware adapter if there is one, otherwise a software
    /// fallback. `WGPU_BACKEND` (e.g. `vulkan`, `gl`) restricts the backends.
    pub fn headless() -> Result<Self, RenderError> {
        let desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        let backends = desc.backends;
        let instance = wgpu::Instance::new(desc);
        let request = |force_fallback_adapter: bool| {
            pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::HighPerformance,
                force_fallback_adapter,
                compatible_surface: None,
                apply_limit_buckets: false,
            }))
        };
        let adapter =
            request(false)
                .or_else(|_| request(true))
                .map_err(|_| RenderError::NoAdapter {
                    backends: format!("{backends:?}"),
                    env: std::env::var("WGPU_BACKEND").unwrap_or_else(|_| "unset".into()),
                })?;
        // Modest limits that software rasterizers meet, with the adapter's texture size so
        // large figures fit.
        let required_limits = wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits());
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("edla device"),
            required_features: wgpu::Features::empty(),
            required_limits,
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        }))
        .map_err(|e| RenderError::Device(e.to_string()))?;
        Ok(Self {
            instance,
            adapter,
            device,
            queue,
        })
    }

    /// One line describing the adapter: name, backend, device type, driver.
    pub fn describe(&self) -> String {
        let i = self.adapter.get_info();
        format!(
            "adapter: {} ({:?}, {:?}, driver {} {})",
            i.name, i.backend, i.device_type, i.driver, i.driver_info
        )
    }
}
