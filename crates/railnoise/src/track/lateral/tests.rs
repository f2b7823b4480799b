//! Tests of the lateral track.

use super::*;
use crate::track::vibration::trapezoidal_squared_integral as trapezoidal;
use crate::track::BeamTheory;

/// A contact off the crown, so that every coupling term is present.
fn off_crown() -> ContactPoint {
    ContactPoint {
        lateral_offset: 0.02,
        ..ContactPoint::uic60_crown()
    }
}

#[test]
fn defaults_are_valid_and_a_bad_field_is_named() {
    CoupledTrack::table_1().validate().unwrap();
    let mut track = CoupledTrack::table_1();
    track.lateral.rotational_pad_stiffness = -1.0;
    let message = track.validate().unwrap_err().to_string();
    assert!(message.contains("rotational_pad_stiffness"), "{message}");
}

#[test]
fn receptance_matrix_is_reciprocal() {
    let track = CoupledTrack::table_1();
    for f in [30.0, 800.0, 4000.0] {
        let a = track.contact_receptance(f, &off_crown());
        assert_eq!(a[0][1], a[1][0], "{f} Hz");
        assert!(a[0][1].norm() > 0.0, "{f} Hz: the cross term is present");
    }
}

#[test]
fn uncoupled_vertical_term_is_the_vertical_receptance() {
    // e = 0 and h = 0: the same expression as TrackParameters::point_receptance plus 0·α_θ.
    let track = CoupledTrack::table_1();
    let centre = ContactPoint {
        lateral_offset: 0.0,
        height_above_shear_centre: 0.0,
    };
    for f in [10.0, 250.0, 1000.0, 5000.0] {
        let a = track.contact_receptance(f, &centre);
        assert_eq!(a[0][0], track.vertical.point_receptance(f), "{f} Hz");
        assert_eq!(a[0][1], Complex64::new(0.0, 0.0));
    }
}

#[test]
fn lateral_bending_tends_to_the_static_beam_on_elastic_foundation() {
    // Euler–Bernoulli rail, 1 mHz: β/(2k) = 1/(8 EI_z β³), β⁴ = k/(4 EI_z) (Hetényi), with
    // the complex static foundation k and EI_z. The dynamic correction is of order
    // m ω²/k ≈ 1e-10, so 1e-6 leaves room only for rounding.
    let mut track = CoupledTrack::table_1();
    track.vertical.beam_theory = BeamTheory::EulerBernoulli;
    let bending = track.lateral_bending();
    let k = bending.foundation_stiffness(0.0);
    let stiffness = complex_stiffness(
        bending.rail_youngs_modulus * bending.rail_second_moment_of_area,
        bending.rail_loss_factor,
    );
    let beta = (k / (4.0 * stiffness)).powf(0.25);
    let static_value = 1.0 / (8.0 * stiffness * beta.powi(3));
    let lateral = track.contact_receptance(1e-3, &ContactPoint::uic60_crown())[1][1]
        - UIC60_HEAD_ABOVE_SHEAR_CENTRE.powi(2) * track.torsion_wave(1e-3).receptance(0.0);
    let error = (lateral / static_value - 1.0).norm();
    assert!(error < 1e-6, "relative error {error:e}");
}

#[test]
fn torsion_tends_to_the_static_value() {
    // 1/(2√(GJ k_θ)) with complex GJ and k_θ; the rotary inertia changes it by
    // ρ I_p ω²/k_θ ≈ 1e-14 at 1 mHz.
    let track = CoupledTrack::table_1();
    let torsion = complex_stiffness(
        track.vertical.rail_shear_modulus * track.lateral.rail_torsion_constant,
        track.vertical.rail_loss_factor,
    );
    let foundation = complex_stiffness(
        track.lateral.rotational_pad_stiffness,
        track.lateral.rotational_pad_loss_factor,
    );
    let static_value = 1.0 / (2.0 * (torsion * foundation).sqrt());
    let error = (track.torsion_wave(1e-3).receptance(0.0) / static_value - 1.0).norm();
    assert!(error < 1e-6, "relative error {error:e}");
}

#[test]
fn the_rail_absorbs_power_at_the_contact() {
    // With e^{iωt} the power into the rail is −ω/2 Fᴴ Im(A) F: −Im A must be positive
    // semi-definite (diagonals ≤ 0 and determinant of −Im A ≥ 0) from 10 Hz to 10 kHz.
    let track = CoupledTrack::table_1();
    for f in crate::spectrum::log_spaced(10.0, 10e3, 100) {
        let a = track.contact_receptance(f, &off_crown());
        let (vv, ll, vl) = (-a[0][0].im, -a[1][1].im, -a[0][1].im);
        assert!(
            vv > 0.0 && ll > 0.0,
            "{f} Hz: Im A_vv {}, Im A_ll {}",
            -vv,
            -ll
        );
        let determinant = vv * ll - vl * vl;
        assert!(
            determinant >= -1e-12 * vv * ll,
            "{f} Hz: det {determinant:e}"
        );
    }
}

#[test]
fn lateral_integrals_equal_quadrature() {
    // As in track::vibration: L = 30 / min |Im k|, 2·10⁶ trapezoidal steps; rounding and
    // the O(h²) rule are below 1e-8 here, the 1e-6 is what the closed forms must meet.
    let track = CoupledTrack::table_1();
    let contact = ContactPoint::uic60_crown();
    let h = contact.height_above_shear_centre;
    for f in [100.0, 1000.0, 5000.0] {
        let bending = track.lateral_waves(f);
        let torsion = track.torsion_wave(f);
        let slowest = bending
            .wavenumbers
            .iter()
            .chain([&torsion.wavenumber])
            .map(|k| k.im.abs())
            .fold(f64::INFINITY, f64::min);
        let length = 30.0 / slowest;
        let shear_centre = trapezoidal(|x| bending.receptance(x), length, 2_000_000);
        let error = (bending.squared_integral() / shear_centre - 1.0).abs();
        assert!(
            error < 1e-6,
            "{f} Hz, shear centre: relative error {error:e}"
        );
        let head = trapezoidal(
            |x| bending.receptance(x) + h * h * torsion.receptance(x),
            length,
            2_000_000,
        );
        let error = (track.head_lateral_squared_integral(f, &contact) / head - 1.0).abs();
        assert!(error < 1e-6, "{f} Hz, head: relative error {error:e}");
    }
}

#[test]
fn negative_frequency_gives_the_conjugate() {
    let track = CoupledTrack::table_1();
    let plus = track.torsion_wave(700.0).receptance(1.1);
    let minus = track.torsion_wave(-700.0).receptance(1.1);
    assert!((minus / plus.conj() - 1.0).norm() < 1e-14);
}

#[test]
fn section_constants_are_those_of_the_shipped_table() {
    // The constants are copies of the shipped table; exact equality keeps them one fact.
    let table = include_str!("../../../data/uic60_rail_section_properties.csv");
    // Rows are `quantity,symbol,value,unit`; the quantity may be quoted and hold commas.
    let value = |symbol: &str| -> String {
        let key = format!(",{symbol},");
        let line = table
            .lines()
            .find(|l| l.contains(&key))
            .unwrap_or_else(|| panic!("no {symbol} in the table"));
        let after = line.split(&key).nth(1).unwrap();
        after.split(',').next().unwrap().to_string()
    };
    let number = |symbol: &str| value(symbol).parse::<f64>().unwrap();
    assert_eq!(number("I_z"), UIC60_LATERAL_SECOND_MOMENT);
    assert_eq!(number("I_t"), UIC60_TORSION_CONSTANT);
    assert_eq!(number("I_p"), UIC60_POLAR_MOMENT);
    let lateral_kappa = value("kappa")
        .split(';')
        .nth(1)
        .unwrap()
        .trim()
        .parse::<f64>();
    assert_eq!(lateral_kappa.unwrap(), UIC60_LATERAL_SHEAR_COEFFICIENT);
}

#[test]
fn shear_centre_and_centroid_follow_from_the_outline() {
    // Horizontal strips of the shipped outline: centroid ∫z dA / A and shear centre
    // ∫z dI_z / I_z (flange approximation). 20000 strips resolve the 172 mm height to
    // 9 µm; the constants are rounded to 0.1 mm, hence the 0.1 mm tolerance.
    let outline = crate::radiation::uic60_outline();
    let (bottom, top) = outline
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p[1]), hi.max(p[1]))
        });
    let width = |z: f64| {
        let mut crossings: Vec<f64> = (0..outline.len())
            .filter_map(|i| {
                let (a, b) = (outline[i], outline[(i + 1) % outline.len()]);
                ((a[1] - z) * (b[1] - z) < 0.0)
                    .then(|| a[0] + (z - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
            })
            .collect();
        crossings.sort_by(f64::total_cmp);
        crossings.chunks(2).map(|c| c[1] - c[0]).sum::<f64>()
    };
    let strips = 20_000;
    let dz = (top - bottom) / strips as f64;
    let (mut area, mut first, mut lateral, mut lateral_first) = (0.0, 0.0, 0.0, 0.0);
    for n in 0..strips {
        let z = bottom + (n as f64 + 0.5) * dz;
        let b = width(z);
        area += b * dz;
        first += z * b * dz;
        lateral += b.powi(3) / 12.0 * dz;
        lateral_first += z * b.powi(3) / 12.0 * dz;
    }
    let centroid = first / area;
    let shear_centre = lateral_first / lateral;
    let tolerance = 1e-4;
    let offset = centroid - shear_centre;
    assert!(
        (offset - UIC60_CENTROID_ABOVE_SHEAR_CENTRE).abs() < tolerance,
        "d = {offset}"
    );
    let head = top - shear_centre;
    assert!(
        (head - UIC60_HEAD_ABOVE_SHEAR_CENTRE).abs() < tolerance,
        "h = {head}"
    );
    // And I_z of the outline is the CSV's within 0.1 % (511.96e-8 against 512.30e-8).
    assert!(
        (lateral / UIC60_LATERAL_SECOND_MOMENT - 1.0).abs() < 1e-3,
        "I_z = {lateral:e}"
    );
}
