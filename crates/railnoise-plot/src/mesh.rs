//! The wheel cross-section mesh as SVG and PNG, to scale.

use anyhow::{anyhow, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use railnoise::wheel::fe::Mesh;

use crate::chart::{figure, linear_ticks, Drawing, Figure, TICKS};

/// Boundary of a nine-node element: corners 0–3 with the mid-side nodes 4–7 between them.
const OUTLINE: [usize; 9] = [0, 4, 1, 5, 2, 6, 3, 7, 0];

/// Figure height [px]; the width follows from the section's aspect ratio.
const HEIGHT: u32 = 900;

/// Every element of the mesh in the (z, r) plane \[mm\], equal scales on both axes, with the
/// contact node marked.
pub fn mesh_figure(mesh: &Mesh, title: &str) -> Result<Figure> {
    figure(&MeshPlot::new(mesh, title))
}

/// The mesh and the padded extent of the drawing [mm].
struct MeshPlot<'a> {
    mesh: &'a Mesh,
    title: &'a str,
    z: (f64, f64),
    r: (f64, f64),
}

impl<'a> MeshPlot<'a> {
    fn new(mesh: &'a Mesh, title: &'a str) -> Self {
        let (mut r_min, mut r_max, mut z_min, mut z_max) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for [r, z] in &mesh.nodes {
            (r_min, r_max) = (r_min.min(r * 1e3), r_max.max(r * 1e3));
            (z_min, z_max) = (z_min.min(z * 1e3), z_max.max(z * 1e3));
        }
        let pad = 0.05 * (r_max - r_min);
        MeshPlot {
            mesh,
            title,
            z: (z_min - pad, z_max + pad),
            r: (r_min - pad, r_max + pad),
        }
    }
}

fn mesh_error(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow!("drawing the mesh: {e}")
}

/// Pixels outside the plotting area: label areas and margins (see `draw`).
const FRAME_WIDTH: f64 = 70.0 + 12.0 + 28.0;
const FRAME_HEIGHT: f64 = 44.0 + 24.0 + 40.0;

impl Drawing for MeshPlot<'_> {
    fn size(&self) -> (u32, u32) {
        let (z_range, r_range) = (self.z.1 - self.z.0, self.r.1 - self.r.0);
        let plot_height = f64::from(HEIGHT) - FRAME_HEIGHT;
        let width = (plot_height * z_range / r_range + FRAME_WIDTH).round() as u32;
        (width.max(300), HEIGHT)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        root.fill(&WHITE).map_err(mesh_error)?;
        let mut chart = ChartBuilder::on(root)
            .caption(self.title, ("sans-serif", 16))
            .margin(12)
            .margin_right(28)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(self.z.0..self.z.1, self.r.0..self.r.1)
            .map_err(mesh_error)?;
        let (z_ticks, r_ticks) = (
            linear_ticks(self.z.0, self.z.1),
            linear_ticks(self.r.0, self.r.1),
        );
        chart
            .configure_mesh()
            .x_desc("axial position z [mm]")
            .y_desc("radius r [mm]")
            .x_labels(TICKS)
            .y_labels(TICKS)
            .x_label_formatter(&z_ticks)
            .y_label_formatter(&r_ticks)
            .label_style(("sans-serif", 12))
            .disable_mesh()
            .draw()
            .map_err(mesh_error)?;
        let style = ShapeStyle::from(&RGBColor(0, 114, 178)).stroke_width(1);
        for element in &self.mesh.elements {
            let points: Vec<(f64, f64)> = OUTLINE
                .iter()
                .map(|&k| self.mesh.nodes[element[k]])
                .map(|[r, z]| (z * 1e3, r * 1e3))
                .collect();
            chart
                .draw_series(std::iter::once(PathElement::new(points, style)))
                .map_err(mesh_error)?;
        }
        let [r, z] = self.mesh.nodes[self.mesh.contact_node];
        chart
            .draw_series(std::iter::once(Circle::new(
                (z * 1e3, r * 1e3),
                5,
                RGBColor(213, 94, 0).filled(),
            )))
            .map_err(mesh_error)?;
        Ok(())
    }
}
