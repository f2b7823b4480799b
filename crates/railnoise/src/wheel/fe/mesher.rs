//! Meshing a cross-section polygon with nine-node quadrilaterals of a target size.
//!
//! 1. The outline is divided into segments no longer than twice the element size and the
//!    interior is filled with a triangular lattice of the same spacing; a constrained
//!    Delaunay triangulation joins the points.
//! 2. Each triangle is split into three quadrilaterals through its centroid and edge
//!    mid-points, so the quadrilaterals have about the target size and every angle is between
//!    roughly 60° and 150° for well-shaped triangles. Every section, however irregular, gets
//!    an all-quadrilateral mesh this way.
//! 3. Mid-side and centre nodes make them nine-node elements; mid-side nodes on the outline
//!    lie on its straight edges, so the mesh covers the polygon exactly.

use std::collections::HashMap;

use crate::error::{Allowed, Error, Result};
use crate::units::{require_positive, Unit};
use crate::wheel::fe::mesh::Mesh;
use crate::wheel::fe::polygon::{self, SectionPolygon};
use crate::wheel::fe::splitmix::SplitMix;
use crate::wheel::fe::triangulation::Triangulation;

/// More elements than this signals an element size far too small for the section.
pub const MAX_ELEMENTS: usize = 200_000;

/// About how many elements [`mesh`] makes of `section` at `element_size` \[m\]: three
/// quadrilaterals per lattice triangle of area (√3/4) (2 · element_size)².
pub fn estimated_elements(section: &SectionPolygon, element_size: f64) -> f64 {
    let spacing = 2.0 * element_size;
    3.0 * section.area() / (3f64.sqrt() / 4.0 * spacing * spacing)
}

/// Meshes `section` with quadrilaterals whose edges are about `element_size` \[m\] long.
///
/// # Errors
/// Those of [`SectionPolygon::validate`]; [`Error::OutOfRange`] for an element size that is
/// not positive or would give more than 200 000 elements; [`Error::NonPositiveJacobian`] if
/// an element came out inverted (a bug, reported rather than hidden).
pub fn mesh(section: &SectionPolygon, element_size: f64) -> Result<Mesh> {
    section.validate()?;
    require_positive("element_size", element_size, Unit::M)?;
    let estimate = estimated_elements(section, element_size);
    if estimate > MAX_ELEMENTS as f64 {
        return Err(element_size_error(
            element_size,
            format!(
                "large enough for at most {MAX_ELEMENTS} elements (this one gives about \
                 {estimate:.0})"
            ),
        ));
    }
    let (_, contact) = section.anticlockwise_with_contact();
    let triangulation = triangulated(section, element_size)?;
    check_slivers(&triangulation, element_size)?;
    let (nodes, quads) = split_into_quadrilaterals(&triangulation);
    let mesh = nine_node_mesh(nodes, &quads, contact, section.size());
    mesh.validate()?;
    Ok(mesh)
}

/// An element size [m] refused, with what it must be.
pub(crate) fn element_size_error(element_size: f64, allowed: String) -> Error {
    Error::OutOfRange {
        parameter: "element_size".to_string(),
        value: element_size,
        unit: Unit::M,
        allowed: Allowed::Text(allowed),
    }
}

/// The Delaunay triangulation of the section: its outline split into segments of twice the
/// element size, and a lattice of that spacing inside.
fn triangulated(section: &SectionPolygon, element_size: f64) -> Result<Triangulation> {
    let spacing = 2.0 * element_size;
    let (outline, _) = section.anticlockwise_with_contact();
    let mut triangulation =
        Triangulation::of_polygon(&outline, section.size()).ok_or_else(|| {
            Error::DegenerateSection {
                reason: "the outline could not be triangulated (is it a simple polygon?)"
                    .to_string(),
            }
        })?;
    subdivide_outline(&mut triangulation, &outline, spacing);
    for p in lattice(&outline, spacing) {
        triangulation.insert_interior(p);
    }
    Ok(triangulation)
}

/// Largest aspect ratio (longest edge over the height onto it) of a triangle of the mesh.
/// An equilateral triangle has 1.15; the meshes of the wheel sections at 1–50 mm stay below
/// about 9 (the lattice keeps half a spacing from the outline). A triangle far beyond is a part
/// of the outline thinner than the elements can follow: its quadrilaterals would be slivers
/// whose stiffness has no meaning (a 2 µm web meshed at 10 mm gives 0 Hz modes).
pub const MAX_ASPECT_RATIO: f64 = 30.0;

/// The worst triangle's aspect ratio and centroid.
fn worst_triangle(t: &Triangulation) -> (f64, [f64; 2]) {
    let mut worst = (0.0, [0.0, 0.0]);
    for &[a, b, c] in &t.triangles {
        let (p, q, r) = (t.points[a], t.points[b], t.points[c]);
        let longest = [(p, q), (q, r), (r, p)]
            .iter()
            .map(|(u, v)| (u[0] - v[0]).hypot(u[1] - v[1]))
            .fold(0.0, f64::max);
        let doubled_area = ((q[0] - p[0]) * (r[1] - p[1]) - (r[0] - p[0]) * (q[1] - p[1])).abs();
        let aspect = longest * longest / doubled_area;
        if aspect.is_nan() || aspect > worst.0 {
            let centroid = [(p[0] + q[0] + r[0]) / 3.0, (p[1] + q[1] + r[1]) / 3.0];
            worst = (aspect, centroid);
        }
    }
    worst
}

/// Refuses a triangulation with a sliver: the outline is locally thinner than the elements.
fn check_slivers(t: &Triangulation, element_size: f64) -> Result<()> {
    let (aspect, at) = worst_triangle(t);
    if aspect <= MAX_ASPECT_RATIO {
        return Ok(());
    }
    Err(element_size_error(
        element_size,
        format!(
            "small enough to follow the outline: near (r, z) = ({:.1}, {:.1}) mm the section is \
             about {} times thinner than the elements (at most {MAX_ASPECT_RATIO} allowed); use a \
             smaller element size or a thicker outline",
            at[0] * 1e3,
            at[1] * 1e3,
            crate::units::significant(aspect, 2),
        ),
    ))
}

/// Splits every outline edge into equal segments no longer than `spacing`.
fn subdivide_outline(triangulation: &mut Triangulation, outline: &[[f64; 2]], spacing: f64) {
    let n = outline.len();
    for i in 0..n {
        let (a, b) = (outline[i], outline[(i + 1) % n]);
        // The small allowance keeps an edge of exactly k spacings at k segments despite
        // rounding in the division.
        let ratio = (a[0] - b[0]).hypot(a[1] - b[1]) / spacing;
        let segments = (ratio - 1e-9).ceil().max(1.0) as usize;
        let mut from = i;
        for k in 1..segments {
            let t = k as f64 / segments as f64;
            let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            from = triangulation.split_boundary_edge(from, (i + 1) % n, p);
        }
    }
}

/// Points of a triangular lattice of the given spacing inside the outline, at least half a
/// spacing from it (closer points would make slivers against the outline segments).
fn lattice(outline: &[[f64; 2]], spacing: f64) -> Vec<[f64; 2]> {
    let (lo, hi) = polygon::bounding_box(outline);
    let row_height = spacing * 3f64.sqrt() / 2.0;
    let rows = ((hi[1] - lo[1]) / row_height).ceil() as usize + 1;
    let columns = ((hi[0] - lo[0]) / spacing).ceil() as usize + 1;
    let mut points = Vec::new();
    let mut jitter = SplitMix::new(0x9E37_79B9_7F4A_7C15);
    for row in 0..rows {
        let shift = if row % 2 == 0 { 0.25 } else { 0.75 };
        for column in 0..columns {
            // A small deterministic jitter keeps lattice points off each other's
            // circumcircles, where the Delaunay diagonal would be ambiguous.
            let p = [
                lo[0]
                    + (column as f64 + shift) * spacing
                    + 0.02 * spacing * jitter.next_symmetric(),
                lo[1] + (row as f64 + 0.5) * row_height + 0.02 * spacing * jitter.next_symmetric(),
            ];
            let clearance = polygon::edges(outline)
                .map(|(a, b)| polygon::distance_to_segment(p, a, b).0)
                .fold(f64::INFINITY, f64::min);
            if clearance >= 0.5 * spacing && polygon::contains(outline, p) {
                points.push(p);
            }
        }
    }
    points
}

/// Nodes shared between elements along an edge, keyed by the edge's end nodes.
#[derive(Default)]
struct EdgeNodes(HashMap<(usize, usize), usize>);

impl EdgeNodes {
    /// The mid-point node of edge a–b, created on first use.
    fn midpoint(&mut self, nodes: &mut Vec<[f64; 2]>, a: usize, b: usize) -> usize {
        *self.0.entry((a.min(b), a.max(b))).or_insert_with(|| {
            let (p, q) = (nodes[a], nodes[b]);
            nodes.push([(p[0] + q[0]) / 2.0, (p[1] + q[1]) / 2.0]);
            nodes.len() - 1
        })
    }
}

/// Three four-node quadrilaterals per triangle, corners anticlockwise.
fn split_into_quadrilaterals(t: &Triangulation) -> (Vec<[f64; 2]>, Vec<[usize; 4]>) {
    let mut nodes = t.points.clone();
    let mut edges = EdgeNodes::default();
    let mut quads = Vec::with_capacity(3 * t.triangles.len());
    for &[a, b, c] in &t.triangles {
        let ab = edges.midpoint(&mut nodes, a, b);
        let bc = edges.midpoint(&mut nodes, b, c);
        let ca = edges.midpoint(&mut nodes, c, a);
        let (pa, pb, pc) = (nodes[a], nodes[b], nodes[c]);
        nodes.push([(pa[0] + pb[0] + pc[0]) / 3.0, (pa[1] + pb[1] + pc[1]) / 3.0]);
        let g = nodes.len() - 1;
        quads.extend([[a, ab, g, ca], [b, bc, g, ab], [c, ca, g, bc]]);
    }
    (nodes, quads)
}

/// Nine-node elements from four-node quadrilaterals, with the contact, bore and surface nodes.
fn nine_node_mesh(
    mut nodes: Vec<[f64; 2]>,
    quads: &[[usize; 4]],
    contact: usize,
    scale: f64,
) -> Mesh {
    let mut edges = EdgeNodes::default();
    let mut uses: HashMap<(usize, usize), usize> = HashMap::new();
    let mut elements = Vec::with_capacity(quads.len());
    for q in quads {
        let mids = [0, 1, 2, 3].map(|k| edges.midpoint(&mut nodes, q[k], q[(k + 1) % 4]));
        for k in 0..4 {
            let (a, b) = (q[k], q[(k + 1) % 4]);
            *uses.entry((a.min(b), a.max(b))).or_default() += 1;
        }
        let centre = [
            q.iter().map(|&k| nodes[k][0]).sum::<f64>() / 4.0,
            q.iter().map(|&k| nodes[k][1]).sum::<f64>() / 4.0,
        ];
        nodes.push(centre);
        let c = nodes.len() - 1;
        elements.push([
            q[0], q[1], q[2], q[3], mids[0], mids[1], mids[2], mids[3], c,
        ]);
    }
    // Outline edges belong to one element; taken in that element's anticlockwise sense they
    // chain round the outline anticlockwise: corner → (mid-side, next corner).
    let mut next: HashMap<usize, (usize, usize)> = HashMap::new();
    for (q, e) in quads.iter().zip(&elements) {
        for k in 0..4 {
            let (a, b) = (q[k], q[(k + 1) % 4]);
            if uses[&(a.min(b), a.max(b))] == 1 {
                next.insert(a, (e[4 + k], b));
            }
        }
    }
    let mut surface_nodes = vec![contact];
    let mut at = contact;
    while let Some(&(mid, corner)) = next.get(&at) {
        if corner == contact || surface_nodes.len() > 2 * next.len() {
            surface_nodes.push(mid);
            break;
        }
        surface_nodes.extend([mid, corner]);
        at = corner;
    }
    let r_min = nodes.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
    let bore_nodes = surface_nodes
        .iter()
        .copied()
        .filter(|&k| nodes[k][0] <= r_min + 1e-9 * scale)
        .collect();
    Mesh {
        nodes,
        elements,
        contact_node: contact,
        bore_nodes,
        surface_nodes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wheel::fe::section::WheelSection;

    fn rectangle() -> SectionPolygon {
        SectionPolygon {
            vertices: vec![[0.1, 0.0], [0.5, 0.0], [0.5, 0.02], [0.1, 0.02]],
            contact_point: [0.5, 0.01],
        }
    }

    #[test]
    fn mesh_covers_the_section_exactly() {
        for section in [
            rectangle(),
            WheelSection::uic_920_freight().outline().unwrap(),
        ] {
            for size in [0.02, 0.007] {
                let m = mesh(&section, size).unwrap();
                let (v, exact) = (m.volume(), section.volume());
                assert!(
                    (v - exact).abs() < 1e-12 * exact,
                    "h = {size}: {v} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn special_nodes_are_where_they_belong() {
        let m = mesh(&rectangle(), 0.005).unwrap();
        assert_eq!(m.nodes[m.contact_node], [0.5, 0.01]);
        assert_eq!(m.surface_nodes[0], m.contact_node);
        // Outline in triangle edges of at most 10 mm: 40 + 1 + 1 + 40 + 2 = 84 (the contact
        // point splits the 20 mm edge at r = 0.5 m). Each triangle edge carries two
        // quadrilateral edges, each with a corner and a mid-side node: 4 nodes per segment.
        assert_eq!(m.surface_nodes.len(), 4 * 84);
        // The bore at r = 0.1 m: 2 segments → 8 node intervals → 9 nodes.
        assert_eq!(m.bore_nodes.len(), 9);
        assert!(m.bore_nodes.iter().all(|&k| m.nodes[k][0] == 0.1));
    }

    #[test]
    fn element_size_follows_the_target() {
        let section = WheelSection::uic_920_freight().outline().unwrap();
        let coarse = mesh(&section, 0.02).unwrap().elements.len();
        let fine = mesh(&section, 0.01).unwrap().elements.len();
        // Halving the size roughly quadruples the count (boundary layers make it less).
        let ratio = fine as f64 / coarse as f64;
        assert!((2.5..5.0).contains(&ratio), "{coarse} → {fine}");
        let area_per_element = section.area() / fine as f64;
        assert!(
            (0.3e-4..2.0e-4).contains(&area_per_element),
            "{area_per_element}"
        );
    }

    #[test]
    fn sections_keep_well_shaped_elements() {
        let section = WheelSection::uic_920_freight().outline().unwrap();
        for size in [0.001, 0.003, 0.01, 0.02, 0.05] {
            let (aspect, _) = worst_triangle(&triangulated(&section, size).unwrap());
            println!("element size {size} m: worst aspect ratio {aspect:.2}");
            assert!(aspect < MAX_ASPECT_RATIO / 3.0, "{size} m: {aspect}");
        }
    }

    #[test]
    fn an_outline_thinner_than_its_elements_is_refused() {
        let web = |thickness: f64| {
            let vertices = vec![[0.1, 0.0], [0.46, 0.0], [0.46, thickness], [0.1, thickness]];
            SectionPolygon {
                vertices,
                contact_point: [0.46, thickness / 2.0],
            }
        };
        let error = mesh(&web(2e-6), 0.01).unwrap_err().to_string();
        assert!(error.contains("thinner than the elements"), "{error}");
        // The same web 20 mm thick meshes.
        assert!(mesh(&web(0.02), 0.01).is_ok());
    }

    #[test]
    fn absurd_element_sizes_are_rejected() {
        assert!(mesh(&rectangle(), 0.0).is_err());
        assert!(mesh(&rectangle(), 1e-5).is_err());
    }
}
