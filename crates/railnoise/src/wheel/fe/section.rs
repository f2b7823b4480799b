//! A parametric monobloc wheel cross-section: hub, straight web, rim and flange.
//!
//! Axial positions z are measured from the taping line (the nominal rolling circle, where the
//! contact point lies), positive towards the field side of the rim (away from the flange).
//! The outline is built from rectangles: hub [r_bore, r_hub] × hub width, web [r_hub, r_rim] ×
//! web thickness, rim [r_tread − rim depth, r_tread] × rim width, and a trapezoidal flange on
//! the back (flange-side) face. The four re-entrant corners where the web meets hub and rim
//! are rounded with circular fillets, as on real wheels; a real tread is coned and the web
//! curved, which this idealisation leaves out.

use std::f64::consts::FRAC_PI_2;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::units::{require_non_negative, require_positive, Unit};
use crate::wheel::fe::polygon::SectionPolygon;

/// Straight segments per quarter-circle fillet (chord error 1 − cos 11.25° ≈ 2 % of the radius).
const FILLET_SEGMENTS: usize = 4;

/// Dimensions of a wheel cross-section. All in metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelSection {
    /// Tread (rolling) radius at the taping line \[m\].
    pub tread_radius: f64,
    /// Axial width of the rim \[m\].
    pub rim_width: f64,
    /// Radial depth of the rim below the tread \[m\].
    pub rim_depth: f64,
    /// Distance from the back (flange-side) face of the rim to the taping line \[m\].
    pub taping_line_offset: f64,
    /// Height of the flange above the tread \[m\]; 0 for no flange.
    pub flange_height: f64,
    /// Axial width of the flange where it meets the tread \[m\].
    pub flange_root_width: f64,
    /// Axial width of the flange at its tip \[m\].
    pub flange_tip_width: f64,
    /// Axial thickness of the web \[m\].
    pub web_thickness: f64,
    /// Axial position of the web mid-plane relative to the taping line \[m\].
    pub web_offset: f64,
    /// Radius of the hub bore (the axle's wheel seat) \[m\].
    pub hub_bore_radius: f64,
    /// Outer radius of the hub, where the web starts \[m\].
    pub hub_outer_radius: f64,
    /// Axial width (length) of the hub \[m\].
    pub hub_width: f64,
    /// Axial position of the hub mid-width relative to the taping line \[m\].
    pub hub_offset: f64,
    /// Radius of the fillets where the web meets hub and rim \[m\]; 0 for sharp corners.
    pub fillet_radius: f64,
}

impl WheelSection {
    /// An idealised UIC 920 mm freight wheel (the wheel of Fig. 8 and section 6.2).
    ///
    /// Sources of the dimensions (see `docs/wheel-modes.md` for the discussion):
    /// - tread radius 460 mm: the paper's r = 0.46 m (section 4.3), nominal diameter 920 mm;
    /// - rim width 135 mm, taping line 70 mm from the back face of the rim, flange height
    ///   28 mm: the standard values for UIC wheelsets (EN 13715 / UIC 510-2 profile S1002);
    /// - flange widths 45 mm at the root and 15 mm at the tip: a trapezoid 32.5 mm wide 10 mm
    ///   above the tread, the nominal S1002 flange thickness;
    /// - rim depth 65 mm: the 40 mm of radial wear allowed from 920 to 840 mm diameter plus a
    ///   25 mm residual rim;
    /// - bore radius 100 mm: a 200 mm wheel seat, typical of 22.5 t freight axles;
    /// - hub outer radius 145 mm, hub width 175 mm, web 28 mm thick, web and hub offsets
    ///   −15 mm and −5 mm (towards the flange), fillets 25 mm: engineering estimates of the
    ///   proportions of such wheels, not taken from a drawing.
    pub fn uic_920_freight() -> Self {
        WheelSection {
            tread_radius: 0.460,
            rim_width: 0.135,
            rim_depth: 0.065,
            taping_line_offset: 0.070,
            flange_height: 0.028,
            flange_root_width: 0.045,
            flange_tip_width: 0.015,
            web_thickness: 0.028,
            web_offset: -0.015,
            hub_bore_radius: 0.100,
            hub_outer_radius: 0.145,
            hub_width: 0.175,
            hub_offset: -0.005,
            fillet_radius: 0.025,
        }
    }

    /// Checks every dimension and that the parts fit together: the web ends inside the hub
    /// and the rim with room for the fillets, and the flange and taping line lie on the rim.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for a non-positive dimension, [`Error::Inconsistent`] when the
    /// parts do not fit.
    pub fn validate(&self) -> Result<()> {
        for (field, value) in [
            ("tread_radius", self.tread_radius),
            ("rim_width", self.rim_width),
            ("rim_depth", self.rim_depth),
            ("web_thickness", self.web_thickness),
            ("hub_bore_radius", self.hub_bore_radius),
            ("hub_outer_radius", self.hub_outer_radius),
            ("hub_width", self.hub_width),
        ] {
            require_positive(field, value, Unit::M)?;
        }
        for (field, value) in [
            ("taping_line_offset", self.taping_line_offset),
            ("flange_height", self.flange_height),
            ("flange_root_width", self.flange_root_width),
            ("flange_tip_width", self.flange_tip_width),
            ("fillet_radius", self.fillet_radius),
        ] {
            require_non_negative(field, value, Unit::M)?;
        }
        crate::units::require_finite("web_offset", self.web_offset, Unit::M)?;
        crate::units::require_finite("hub_offset", self.hub_offset, Unit::M)?;
        let l = self.levels();
        let f = self.fillet_radius;
        let mm = |x: f64| x * 1e3;
        let checks = [
            (
                l.rim_inner - self.hub_outer_radius >= 2.0 * f + 1e-6,
                format!(
                    "the web ({:.1} mm long from hub to rim) must be longer than two fillet radii \
                     ({:.1} mm)",
                    mm(l.rim_inner - self.hub_outer_radius),
                    mm(2.0 * f)
                ),
            ),
            (
                self.hub_bore_radius < self.hub_outer_radius,
                "hub_bore_radius must be smaller than hub_outer_radius".to_string(),
            ),
            (
                l.web_low - l.hub_low >= f + 1e-6 && l.hub_high - l.web_high >= f + 1e-6,
                format!(
                    "the web (z = {:.1} … {:.1} mm) must end inside the hub (z = {:.1} … {:.1} mm) \
                     with room for the {:.1} mm fillets",
                    mm(l.web_low),
                    mm(l.web_high),
                    mm(l.hub_low),
                    mm(l.hub_high),
                    mm(f)
                ),
            ),
            (
                l.web_low - l.rim_back >= f + 1e-6 && l.rim_field - l.web_high >= f + 1e-6,
                format!(
                    "the web (z = {:.1} … {:.1} mm) must end inside the rim (z = {:.1} … {:.1} mm) \
                     with room for the {:.1} mm fillets",
                    mm(l.web_low),
                    mm(l.web_high),
                    mm(l.rim_back),
                    mm(l.rim_field),
                    mm(f)
                ),
            ),
            (
                self.flange_root_width < self.taping_line_offset
                    && self.flange_tip_width <= self.flange_root_width
                    && (self.flange_height == 0.0 || self.flange_tip_width > 0.0),
                format!(
                    "the flange ({:.1} mm at the root, {:.1} mm at the tip) must be narrower at the \
                     tip than at the root and end before the taping line ({:.1} mm from the back \
                     face)",
                    mm(self.flange_root_width),
                    mm(self.flange_tip_width),
                    mm(self.taping_line_offset)
                ),
            ),
            (
                self.taping_line_offset < self.rim_width,
                "the taping line must lie on the rim (taping_line_offset < rim_width)".to_string(),
            ),
        ];
        match checks.into_iter().find(|(ok, _)| !ok) {
            Some((_, message)) => Err(Error::Inconsistent {
                message: format!("wheel section: {message}"),
            }),
            None => Ok(()),
        }
    }

    fn levels(&self) -> Levels {
        let rim_back = -self.taping_line_offset;
        Levels {
            rim_back,
            rim_field: rim_back + self.rim_width,
            rim_inner: self.tread_radius - self.rim_depth,
            web_low: self.web_offset - self.web_thickness / 2.0,
            web_high: self.web_offset + self.web_thickness / 2.0,
            hub_low: self.hub_offset - self.hub_width / 2.0,
            hub_high: self.hub_offset + self.hub_width / 2.0,
        }
    }

    /// The outline as a polygon, anticlockwise in the (r, z) plane, with the contact point at
    /// (tread radius, 0).
    ///
    /// # Errors
    /// As for [`Self::validate`].
    pub fn outline(&self) -> Result<SectionPolygon> {
        self.validate()?;
        let l = self.levels();
        let (rb, rh, ri, rt) = (
            self.hub_bore_radius,
            self.hub_outer_radius,
            l.rim_inner,
            self.tread_radius,
        );
        let mut v: Vec<[f64; 2]> = Vec::new();
        // Back side (low z), outwards from the bore.
        v.push([rb, l.hub_low]);
        v.push([rh, l.hub_low]);
        self.corner(&mut v, [rh, l.web_low], [0.0, 1.0], [1.0, 0.0]);
        self.corner(&mut v, [ri, l.web_low], [1.0, 0.0], [0.0, -1.0]);
        v.push([ri, l.rim_back]);
        if self.flange_height > 0.0 {
            let tip = rt + self.flange_height;
            v.push([tip, l.rim_back]);
            v.push([tip, l.rim_back + self.flange_tip_width]);
            v.push([rt, l.rim_back + self.flange_root_width]);
        } else {
            v.push([rt, l.rim_back]);
        }
        // Tread, then the field side (high z) back to the bore.
        v.push([rt, l.rim_field]);
        v.push([ri, l.rim_field]);
        self.corner(&mut v, [ri, l.web_high], [0.0, -1.0], [-1.0, 0.0]);
        self.corner(&mut v, [rh, l.web_high], [-1.0, 0.0], [0.0, 1.0]);
        v.push([rh, l.hub_high]);
        v.push([rb, l.hub_high]);
        let polygon = SectionPolygon {
            vertices: v,
            contact_point: [rt, 0.0],
        };
        polygon.validate()?;
        Ok(polygon)
    }

    /// Appends the right-angle corner at `p` between an edge arriving along `d_in` and one
    /// leaving along `d_out`, rounded with the fillet radius. The arc starts R before the
    /// corner and ends R after it, about the centre p − R d_in + R d_out.
    fn corner(&self, v: &mut Vec<[f64; 2]>, p: [f64; 2], d_in: [f64; 2], d_out: [f64; 2]) {
        let radius = self.fillet_radius;
        if radius == 0.0 {
            v.push(p);
            return;
        }
        let centre = [
            p[0] - radius * d_in[0] + radius * d_out[0],
            p[1] - radius * d_in[1] + radius * d_out[1],
        ];
        for k in 0..=FILLET_SEGMENTS {
            let t = FRAC_PI_2 * k as f64 / FILLET_SEGMENTS as f64;
            let (s, c) = t.sin_cos();
            v.push([
                centre[0] - radius * c * d_out[0] + radius * s * d_in[0],
                centre[1] - radius * c * d_out[1] + radius * s * d_in[1],
            ]);
        }
    }
}

/// Axial levels and the rim's inner radius [m].
struct Levels {
    rim_back: f64,
    rim_field: f64,
    rim_inner: f64,
    web_low: f64,
    web_high: f64,
    hub_low: f64,
    hub_high: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wheel::fe::polygon::signed_area;

    #[test]
    fn preset_outline_is_simple_and_anticlockwise() {
        let outline = WheelSection::uic_920_freight().outline().unwrap();
        assert!(signed_area(&outline.vertices) > 0.0);
        assert_eq!(outline.contact_point, [0.46, 0.0]);
    }

    #[test]
    fn volume_matches_the_sum_of_the_parts() {
        // Without fillets and flange the wheel is three rings: V = 2π Σ r̄ A.
        let mut s = WheelSection::uic_920_freight();
        s.fillet_radius = 0.0;
        s.flange_height = 0.0;
        s.flange_root_width = 0.0;
        s.flange_tip_width = 0.0;
        let ring =
            |r0: f64, r1: f64, width: f64| std::f64::consts::PI * (r1 * r1 - r0 * r0) * width;
        let ri = s.tread_radius - s.rim_depth;
        let expected = ring(s.hub_bore_radius, s.hub_outer_radius, s.hub_width)
            + ring(s.hub_outer_radius, ri, s.web_thickness)
            + ring(ri, s.tread_radius, s.rim_width);
        let volume = s.outline().unwrap().volume();
        assert!((volume - expected).abs() < 1e-12, "{volume} vs {expected}");
    }

    #[test]
    fn fillets_add_material_at_reentrant_corners() {
        let s = WheelSection::uic_920_freight();
        let mut sharp = s.clone();
        sharp.fillet_radius = 0.0;
        let added = s.outline().unwrap().area() - sharp.outline().unwrap().area();
        // Each fillet is the square R² less the inscribed polygon of the quarter circle,
        // FILLET_SEGMENTS triangles of area R² sin(π / 2·FILLET_SEGMENTS) / 2.
        let half_angle = std::f64::consts::FRAC_PI_4 / FILLET_SEGMENTS as f64;
        let inscribed = FILLET_SEGMENTS as f64 * (2.0 * half_angle).sin() / 2.0;
        let expected = 4.0 * (1.0 - inscribed) * s.fillet_radius.powi(2);
        assert!((added - expected).abs() < 1e-12, "{added} vs {expected}");
    }

    #[test]
    fn parts_that_do_not_fit_are_rejected() {
        let mut s = WheelSection::uic_920_freight();
        s.web_thickness = 0.2;
        assert!(matches!(s.validate(), Err(Error::Inconsistent { .. })));
        let mut s = WheelSection::uic_920_freight();
        s.hub_outer_radius = 0.09;
        assert!(s.validate().is_err());
        let mut s = WheelSection::uic_920_freight();
        s.rim_depth = -0.01;
        let err = s.validate().unwrap_err().to_string();
        assert!(err.contains("rim_depth = -0.01 m"), "{err}");
    }
}
