//! Offscreen rendering: an egui frame (with the globe's paint callback) into a texture, read
//! back to the CPU (rows padded to 256 bytes) and written as PNG. No window, no display.

use std::sync::mpsc;

use super::error::RenderError;
use super::figure::Figure;
use super::globe::{DEPTH_FORMAT, GlobeResources};
use super::gpu::Gpu;

/// The layout is designed at this size (points); larger images scale it up.
pub const DESIGN_SIZE_PT: [f32; 2] = [1280.0, 720.0];

/// Colour format of offscreen targets: egui blends in gamma space on a non-sRGB target, as it is
/// designed to; our shaders encode sRGB themselves there.
const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// An RGBA8 image (sRGB-encoded, row-major, tightly packed).
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    /// Width (px).
    pub width: u32,
    /// Height (px).
    pub height: u32,
    /// Pixels, 4 bytes each.
    pub rgba: Vec<u8>,
}

impl Image {
    /// The pixel at (x, y) as [r, g, b, a].
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = ((y * self.width + x) * 4) as usize;
        [
            self.rgba[i],
            self.rgba[i + 1],
            self.rgba[i + 2],
            self.rgba[i + 3],
        ]
    }

    /// Encodes as an RGB PNG.
    pub fn to_png(&self) -> Result<Vec<u8>, RenderError> {
        let rgb: Vec<u8> = self
            .rgba
            .chunks_exact(4)
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect();
        let mut out = Vec::new();
        image::codecs::png::PngEncoder::new(&mut out)
            .write_image(
                &rgb,
                self.width,
                self.height,
                image::ExtendedColorType::Rgb8,
            )
            .map_err(|e| RenderError::Png {
                path: "(memory)".into(),
                message: e.to_string(),
            })?;
        Ok(out)
    }

    /// Writes an RGB PNG file.
    pub fn save_png(&self, path: &std::path::Path) -> Result<(), RenderError> {
        let bytes = self.to_png()?;
        std::fs::write(path, bytes).map_err(|e| RenderError::Png {
            path: path.display().to_string(),
            message: e.to_string(),
        })
    }
}

use image::ImageEncoder as _;

/// Renders figures offscreen at a fixed size.
pub struct OffscreenRenderer {
    width: u32,
    height: u32,
    pixels_per_point: f32,
    ctx: egui::Context,
    renderer: egui_wgpu::Renderer,
    color: wgpu::Texture,
    color_view: wgpu::TextureView,
    msaa_view: Option<wgpu::TextureView>,
    depth_view: wgpu::TextureView,
    readback: wgpu::Buffer,
    padded_row_bytes: u32,
}

impl OffscreenRenderer {
    /// A renderer for `width × height` images with `msaa_samples` (1 or 4), the figure layout
    /// scaled from its design size ([`DESIGN_SIZE_PT`]).
    pub fn new(gpu: &Gpu, width: u32, height: u32, msaa_samples: u32) -> Result<Self, RenderError> {
        let ppp = (width as f32 / DESIGN_SIZE_PT[0])
            .min(height as f32 / DESIGN_SIZE_PT[1])
            .max(0.25);
        Self::new_with_scale(gpu, width, height, msaa_samples, ppp)
    }

    /// A renderer with an explicit scale: `pixels_per_point` physical pixels per egui point
    /// (1 draws a UI at its window size, as a screenshot of it would).
    pub fn new_with_scale(
        gpu: &Gpu,
        width: u32,
        height: u32,
        msaa_samples: u32,
        pixels_per_point: f32,
    ) -> Result<Self, RenderError> {
        let max = gpu.device.limits().max_texture_dimension_2d;
        if !(64..=max).contains(&width) || !(64..=max).contains(&height) {
            return Err(RenderError::Size { width, height, max });
        }
        let device = &gpu.device;
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let samples = msaa_samples.max(1);
        let texture = |label, format, usage, sample_count| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size,
                mip_level_count: 1,
                sample_count,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let color = texture(
            "figure colour",
            COLOR_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            1,
        );
        let color_view = color.create_view(&Default::default());
        let msaa_view = (samples > 1).then(|| {
            texture(
                "figure colour msaa",
                COLOR_FORMAT,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
                samples,
            )
            .create_view(&Default::default())
        });
        let depth_view = texture(
            "figure depth",
            DEPTH_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
            samples,
        )
        .create_view(&Default::default());
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let padded_row_bytes = (width * 4).div_ceil(align) * align;
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("figure readback"),
            size: u64::from(padded_row_bytes) * u64::from(height),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut renderer = egui_wgpu::Renderer::new(
            device,
            COLOR_FORMAT,
            egui_wgpu::RendererOptions {
                msaa_samples: samples,
                depth_stencil_format: Some(DEPTH_FORMAT),
                // Ordered (position-keyed) dithering is deterministic; off keeps flat fills exact.
                dithering: false,
                predictable_texture_filtering: false,
            },
        );
        renderer.callback_resources.insert(GlobeResources::new(
            device,
            &gpu.queue,
            COLOR_FORMAT,
            samples,
        ));
        let ctx = egui::Context::default();
        super::style::apply(&ctx);
        Ok(Self {
            width,
            height,
            pixels_per_point,
            ctx,
            renderer,
            color,
            color_view,
            msaa_view,
            depth_view,
            readback,
            padded_row_bytes,
        })
    }

    fn raw_input(&self) -> egui::RawInput {
        let ppp = self.pixels_per_point();
        let size = egui::vec2(self.width as f32, self.height as f32) / ppp;
        let mut input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, size)),
            time: Some(0.0),
            predicted_dt: 1.0 / 60.0,
            focused: false,
            ..Default::default()
        };
        input
            .viewports
            .entry(egui::ViewportId::ROOT)
            .or_default()
            .native_pixels_per_point = Some(ppp);
        input
    }

    /// Physical pixels per egui point.
    pub fn pixels_per_point(&self) -> f32 {
        self.pixels_per_point
    }

    /// Renders a figure and reads it back.
    pub fn render(&mut self, gpu: &Gpu, figure: &Figure) -> Result<Image, RenderError> {
        self.render_ui(gpu, |ui| figure.ui(ui), figure.theme.visuals())
    }

    /// Renders any egui UI (with access to the globe callback) and reads it back. The UI runs
    /// twice and the second pass is drawn: some widgets (plot axes) size themselves from the
    /// previous pass.
    pub fn render_ui(
        &mut self,
        gpu: &Gpu,
        mut ui_fn: impl FnMut(&mut egui::Ui),
        visuals: egui::Visuals,
    ) -> Result<Image, RenderError> {
        let (device, queue) = (&gpu.device, &gpu.queue);
        self.ctx.set_visuals(visuals);
        let first = self.ctx.run_ui(self.raw_input(), &mut ui_fn);
        let mut out = self.ctx.run_ui(self.raw_input(), &mut ui_fn);
        let mut deltas = [
            first.textures_delta,
            std::mem::take(&mut out.textures_delta),
        ];
        let ppp = out.pixels_per_point;
        let prims = self.ctx.tessellate(std::mem::take(&mut out.shapes), ppp);
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: [self.width, self.height],
            pixels_per_point: ppp,
        };
        for d in &mut deltas {
            for (id, list) in d.set.drain() {
                for delta in &list {
                    self.renderer.update_texture(device, queue, id, delta);
                }
            }
        }
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("figure"),
        });
        let callback_buffers =
            self.renderer
                .update_buffers(device, queue, &mut encoder, &prims, &screen);
        {
            let (view, resolve_target) = match &self.msaa_view {
                Some(m) => (m, Some(&self.color_view)),
                None => (&self.color_view, None),
            };
            let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("figure pass"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.depth_view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            let mut pass = pass.forget_lifetime();
            self.renderer.render(&mut pass, &prims, &screen);
        }
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &self.color,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row_bytes),
                    rows_per_image: Some(self.height),
                },
            },
            wgpu::Extent3d {
                width: self.width,
                height: self.height,
                depth_or_array_layers: 1,
            },
        );
        let submission = queue.submit(
            callback_buffers
                .into_iter()
                .chain(std::iter::once(encoder.finish())),
        );
        for d in &mut deltas {
            for id in d.free.drain() {
                self.renderer.free_texture(&id);
            }
        }
        let rgba = self.read_back(device, submission)?;
        Ok(Image {
            width: self.width,
            height: self.height,
            rgba,
        })
    }

    fn read_back(
        &self,
        device: &wgpu::Device,
        submission: wgpu::SubmissionIndex,
    ) -> Result<Vec<u8>, RenderError> {
        let slice = self.readback.slice(..);
        let (tx, rx) = mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        device
            .poll(wgpu::PollType::Wait {
                submission_index: Some(submission),
                timeout: None,
            })
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        rx.recv()
            .map_err(|e| RenderError::Readback(e.to_string()))?
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let row = (self.width * 4) as usize;
        let mut out = Vec::with_capacity(row * self.height as usize);
        {
            let mapped = slice
                .get_mapped_range()
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            for r in mapped.chunks_exact(self.padded_row_bytes as usize) {
                out.extend_from_slice(&r[..row]);
            }
        }
        self.readback.unmap();
        Ok(out)
    }
}
