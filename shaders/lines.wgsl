// Thick antialiased 3D polylines: each instance is one segment, expanded in screen space into a
// quad `width_px` wide, depth tested against the globe. Used for the trajectory and its ground
// track.
override OUTPUT_NEEDS_SRGB_ENCODE: bool = false;

struct Globe {
    view_proj: mat4x4<f32>,
    eye: vec4<f32>,
    light: vec4<f32>,
    ocean: vec4<f32>,
    land: vec4<f32>,
    grid: vec4<f32>,
    viewport: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: Globe;

fn linear_to_srgb(c: vec3<f32>) -> vec3<f32> {
    let lower = c * 12.92;
    let higher = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(higher, lower, c < vec3<f32>(0.0031308));
}

struct Segment {
    @location(0) p0: vec3<f32>,
    @location(1) width_px: f32,
    @location(2) p1: vec3<f32>,
    @location(3) color: vec4<f32>,
};

struct LineOut {
    @builtin(position) clip: vec4<f32>,
    // Signed distance from the centre line (pixels), and the half width.
    @location(0) across_px: f32,
    @location(1) half_width_px: f32,
    @location(2) color: vec4<f32>,
};

@vertex
fn vs_line(@builtin(vertex_index) vi: u32, seg: Segment) -> LineOut {
    // Two triangles: (end, side) per corner.
    var ends = array<f32, 6>(0.0, 0.0, 1.0, 1.0, 0.0, 1.0);
    var sides = array<f32, 6>(-1.0, 1.0, -1.0, -1.0, 1.0, 1.0);
    let c0 = u.view_proj * vec4<f32>(seg.p0, 1.0);
    let c1 = u.view_proj * vec4<f32>(seg.p1, 1.0);
    let half_vp = 0.5 * u.viewport.xy;
    let s0 = c0.xy / c0.w * half_vp;
    let s1 = c1.xy / c1.w * half_vp;
    var dir = s1 - s0;
    if length(dir) < 1e-6 {
        dir = vec2<f32>(1.0, 0.0);
    }
    dir = normalize(dir);
    let normal = vec2<f32>(-dir.y, dir.x);
    // One extra pixel each side for the antialiased edge.
    let half = 0.5 * seg.width_px + 1.0;
    let c = select(c0, c1, ends[vi] > 0.5);
    let along = select(-dir, dir, ends[vi] > 0.5) * 0.5 * seg.width_px;
    let offset_px = normal * sides[vi] * half + along;
    var out: LineOut;
    out.clip = vec4<f32>(c.xy + offset_px / half_vp * c.w, c.z, c.w);
    out.across_px = sides[vi] * half;
    out.half_width_px = 0.5 * seg.width_px;
    out.color = seg.color;
    return out;
}

@fragment
fn fs_line(in: LineOut) -> @location(0) vec4<f32> {
    let coverage = clamp(in.half_width_px + 0.5 - abs(in.across_px), 0.0, 1.0);
    var rgb = in.color.rgb;
    if OUTPUT_NEEDS_SRGB_ENCODE {
        rgb = linear_to_srgb(rgb);
    }
    let a = in.color.a * coverage;
    // Premultiplied alpha, like egui.
    return vec4<f32>(rgb * a, a);
}
