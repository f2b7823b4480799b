//! The UIC 60 (60E1) rail section, the default radiating outline of the rail.

use crate::error::{Error, Result};

/// The outline as shipped: a CSV of 1000 points (y lateral, z vertical) \[m\], its first line
/// naming its source (mantelmax/rolland, BSD-3-Clause, `rolland/database/rail/UIC60.csv`).
pub const UIC60_OUTLINE_CSV: &str = include_str!("../../data/uic60_rail_outline.csv");

/// Reads an outline from CSV text: `#` comment lines, one header line naming two columns in
/// metres (`y_m,z_m`) or millimetres (`y_mm,z_mm`), then one point per line.
///
/// # Errors
/// [`Error::RadiatingBoundary`] naming the line of a malformed or non-finite point, a header
/// that is not one of the two, or fewer than three points.
pub fn outline_from_csv(text: &str) -> Result<Vec<[f64; 2]>> {
    let bad = |reason: String| Error::RadiatingBoundary { reason };
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (_, header) = lines
        .next()
        .ok_or_else(|| bad("the outline has no header line".to_string()))?;
    let scale = match header.trim().replace(' ', "").as_str() {
        "y_m,z_m" => 1.0,
        "y_mm,z_mm" => 1e-3,
        other => {
            return Err(bad(format!(
                "the outline's header is `{other}`; it must be `y_m,z_m` or `y_mm,z_mm`"
            )))
        }
    };
    let points = lines
        .map(|(number, line)| {
            let values: Vec<f64> = line
                .split(',')
                .map(|v| v.trim().parse::<f64>())
                .collect::<std::result::Result<_, _>>()
                .map_err(|e| bad(format!("line {}: {e}", number + 1)))?;
            match values[..] {
                [y, z] if y.is_finite() && z.is_finite() => Ok([y * scale, z * scale]),
                _ => Err(bad(format!(
                    "line {}: a point is two finite numbers, not `{line}`",
                    number + 1
                ))),
            }
        })
        .collect::<Result<Vec<_>>>()?;
    if points.len() < 3 {
        return Err(bad(format!(
            "the outline has {} points; a section needs at least 3",
            points.len()
        )));
    }
    Ok(points)
}

/// The UIC 60 outline \[m\].
pub fn uic60_outline() -> Vec<[f64; 2]> {
    outline_from_csv(UIC60_OUTLINE_CSV).expect("the shipped outline is valid")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_outline_has_its_points_and_extent() {
        let outline = uic60_outline();
        assert_eq!(outline.len(), 1000);
        let (low, high) = outline.iter().fold((f64::MAX, f64::MIN), |(lo, hi), p| {
            (lo.min(p[1]), hi.max(p[1]))
        });
        // Its first line: foot at z = −0.0471 m (a flat edge: exact), head top at z = 0.1249 m,
        // the crown arc's apex, which the 1000 points sample to within 10 µm (5 µm below).
        assert!((low + 0.0471).abs() < 1e-12, "{low}");
        assert!((high - 0.1249).abs() < 1e-5, "{high}");
    }

    #[test]
    fn outlines_in_millimetres_and_bad_lines_are_read_or_named() {
        let mm = outline_from_csv("y_mm,z_mm\n0,0\n10,0\n0,10\n").unwrap();
        assert_eq!(mm[1], [0.01, 0.0]);
        let err = outline_from_csv("y_m,z_m\n0,0\n1,x\n0,1\n")
            .unwrap_err()
            .to_string();
        assert!(err.contains("line 3"), "{err}");
        assert!(outline_from_csv("x,y\n0,0\n").is_err());
        assert!(outline_from_csv("y_m,z_m\n0,0\n1,0\n").is_err());
    }
}
