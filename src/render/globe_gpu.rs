//! The globe's GPU pieces below the pipelines: each view's buffers and bind groups and their
//! layout entries, the surface map's texture with its mip chain, the sphere mesh, Earth's
//! coastlines as line segments.

use wgpu::util::DeviceExt as _;

use bytemuck::{Pod, Zeroable};

use super::imagery::PlanetImage;

/// One polyline segment (an instance of `lines.wgsl`): 44 bytes, attributes packed in order.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct SegmentInstance {
    pub(crate) p0: [f32; 3],
    pub(crate) width_px: f32,
    pub(crate) p1: [f32; 3],
    pub(crate) color: [f32; 4],
}

/// The buffers one globe view draws from: its uniforms, its polyline segments and the bind
/// groups over them.
pub(crate) struct ViewBuffers {
    pub(crate) uniforms: wgpu::Buffer,
    pub(crate) sphere_bind_group: wgpu::BindGroup,
    pub(crate) line_bind_group: wgpu::BindGroup,
    pub(crate) segments: wgpu::Buffer,
    pub(crate) segment_count: u32,
    /// Which of Earth's coastline segments this view draws (ranges of segment indices).
    pub(crate) coastlines: Vec<std::ops::Range<u32>>,
    segment_capacity: usize,
    segment_size: u64,
    /// The map generation the sphere bind group was made for (`u64::MAX`: none yet).
    map_generation: u64,
}

impl ViewBuffers {
    /// A view's buffers; the sphere bind group is made by [`Self::bind_map`].
    pub(crate) fn new(
        device: &wgpu::Device,
        line_layout: &wgpu::BindGroupLayout,
        uniform_size: u64,
        segment_size: u64,
    ) -> Self {
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("globe uniforms"),
            size: uniform_size,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let line_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("line bind group"),
            layout: line_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            }],
        });
        // A placeholder until `bind_map`: the layout's uniform alone cannot make it.
        let sphere_bind_group = line_bind_group.clone();
        let segment_capacity = 2048;
        Self {
            segments: segment_buffer(device, segment_capacity, segment_size),
            uniforms,
            sphere_bind_group,
            line_bind_group,
            segment_count: 0,
            coastlines: Vec::new(),
            segment_capacity,
            segment_size,
            map_generation: u64::MAX,
        }
    }

    /// (Re)makes the sphere bind group over the land mask and the map of `generation`.
    pub(crate) fn bind_map(
        &mut self,
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        mask: (&wgpu::TextureView, &wgpu::Sampler),
        map: (&wgpu::TextureView, &wgpu::Sampler),
        generation: u64,
    ) {
        if self.map_generation == generation {
            return;
        }
        self.sphere_bind_group = sphere_bind_group(device, layout, &self.uniforms, mask, map);
        self.map_generation = generation;
    }

    /// Uploads `count` segments (`bytes`), growing the buffer when needed.
    pub(crate) fn write_segments(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        bytes: &[u8],
        count: usize,
    ) {
        if count > self.segment_capacity {
            self.segment_capacity = count.next_power_of_two();
            self.segments = segment_buffer(device, self.segment_capacity, self.segment_size);
        }
        queue.write_buffer(&self.segments, 0, bytes);
        self.segment_count = count as u32;
    }
}

fn segment_buffer(device: &wgpu::Device, capacity: usize, segment_size: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("polyline segments"),
        size: capacity as u64 * segment_size,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// The sphere's bind group: uniforms, land mask, surface map.
fn sphere_bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    uniforms: &wgpu::Buffer,
    (mask_view, mask_sampler): (&wgpu::TextureView, &wgpu::Sampler),
    (map_view, map_sampler): (&wgpu::TextureView, &wgpu::Sampler),
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("globe bind group"),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::TextureView(mask_view),
            },
            wgpu::BindGroupEntry {
                binding: 2,
                resource: wgpu::BindingResource::Sampler(mask_sampler),
            },
            wgpu::BindGroupEntry {
                binding: 3,
                resource: wgpu::BindingResource::TextureView(map_view),
            },
            wgpu::BindGroupEntry {
                binding: 4,
                resource: wgpu::BindingResource::Sampler(map_sampler),
            },
        ],
    })
}

/// A surface map as an sRGB texture with its mip chain (levels wider than the device allows
/// are left out: WebGL2 guarantees only 2048 px); without a map, a 1-px grey placeholder.
pub(crate) fn map_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    map: Option<&PlanetImage>,
) -> wgpu::TextureView {
    let max = device.limits().max_texture_dimension_2d;
    let mut levels: Vec<(u32, u32, std::borrow::Cow<'_, [u8]>)> = match map {
        Some(m) => std::iter::once((m.width, m.height, std::borrow::Cow::Borrowed(&m.rgba[..])))
            .chain(
                m.mip_levels()
                    .into_iter()
                    .map(|(w, h, d)| (w, h, std::borrow::Cow::Owned(d))),
            )
            .filter(|(w, _, _)| *w <= max)
            .collect(),
        None => Vec::new(),
    };
    if levels.is_empty() {
        levels.push((1, 1, std::borrow::Cow::Borrowed(&[128, 128, 128, 255])));
    }
    let (w, h) = (levels[0].0, levels[0].1);
    let data: Vec<u8> = levels.iter().flat_map(|l| l.2.iter().copied()).collect();
    let texture = device.create_texture_with_data(
        queue,
        &wgpu::TextureDescriptor {
            label: Some("surface map"),
            size: wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
            mip_level_count: levels.len() as u32,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba8UnormSrgb,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        },
        wgpu::util::TextureDataOrder::LayerMajor,
        &data,
    );
    texture.create_view(&wgpu::TextureViewDescriptor::default())
}

/// Unit UV sphere with outward counter-clockwise triangles: (positions, indices).
pub(crate) fn uv_sphere(segments: u32, rings: u32) -> (Vec<[f32; 3]>, Vec<u32>) {
    use std::f32::consts::PI;
    let mut positions = Vec::with_capacity(((segments + 1) * (rings + 1)) as usize);
    for r in 0..=rings {
        let theta = PI * r as f32 / rings as f32;
        for s in 0..=segments {
            let phi = 2.0 * PI * s as f32 / segments as f32;
            positions.push([
                theta.sin() * phi.cos(),
                theta.cos(),
                theta.sin() * phi.sin(),
            ]);
        }
    }
    let row = segments + 1;
    let mut indices = Vec::with_capacity((segments * rings * 6) as usize);
    for r in 0..rings {
        for s in 0..segments {
            let a = r * row + s;
            let b = a + row;
            indices.extend_from_slice(&[a, a + 1, b, a + 1, b + 1, b]);
        }
    }
    (positions, indices)
}

/// A filterable 2D texture seen by the fragment stage, at `binding`.
pub(crate) fn texture_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable: true },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

/// A filtering sampler seen by the fragment stage, at `binding`.
pub(crate) fn sampler_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
        count: None,
    }
}
