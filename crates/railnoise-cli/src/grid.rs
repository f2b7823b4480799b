//! Grids of values on the command line: `start:stop:step`, `a,b,c` or one value.

use anyhow::Result;

use crate::InputError;

/// Most points a grid may have; a typo such as `10:200:0.0001` should not start a week of work.
const MAX_POINTS: usize = 100_000;

/// Parses a grid; `option` names the flag in messages.
pub fn parse_grid(text: &str, option: &str) -> Result<Vec<f64>> {
    let bad = |why: String| InputError(format!("{option} {text:?}: {why}"));
    let number = |s: &str| -> Result<f64, InputError> {
        let value: f64 = s
            .trim()
            .parse()
            .map_err(|_| bad(format!("{:?} is not a number", s.trim())))?;
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(bad(format!("{value} is not a finite positive value")))
        }
    };
    let parts: Vec<&str> = text.split(':').collect();
    let values = match parts.as_slice() {
        [start, stop, step] => {
            let (start, stop, step) = (number(start)?, number(stop)?, number(step)?);
            range(start, stop, step).map_err(bad)?
        }
        [single] => single
            .split(',')
            .map(number)
            .collect::<Result<Vec<_>, _>>()?,
        _ => {
            return Err(
                bad("expected start:stop:step, a comma list, or one value".to_string()).into(),
            )
        }
    };
    if values.is_empty() {
        return Err(bad("no values".to_string()).into());
    }
    Ok(values)
}

/// The points `start, start + step, …` up to `stop` inclusive, or why there are none.
fn range(start: f64, stop: f64, step: f64) -> Result<Vec<f64>, String> {
    if stop < start {
        return Err(format!("stop {stop} is below start {start}"));
    }
    // Counted in f64 and checked before the cast: a tiny step gives a count far beyond usize
    // (1:2:1e-300 is 1e300 points). Inclusive of stop within rounding: 10:200:10 has 20 points.
    let count = ((stop - start) / step + 1e-9).floor() + 1.0;
    if count > MAX_POINTS as f64 {
        return Err(format!(
            "too many points ({count:.4e}); at most {MAX_POINTS}"
        ));
    }
    let values: Vec<f64> = (0..count as usize)
        .map(|i| start + step * i as f64)
        .collect();
    // A step below the spacing of floats at start would repeat values instead of advancing.
    if let Some(pair) = values.windows(2).find(|pair| pair[1] <= pair[0]) {
        return Err(format!(
            "step {step} is too small to advance from {}; use a larger step",
            pair[0]
        ));
    }
    Ok(values)
}

/// The speeds of `--speeds-kmh`, or the scenario's `speed_kmh` without the flag.
///
/// # Errors
/// A bad grid; no flag and no `speed_kmh` in the scenario (named `source`).
pub fn speeds_or_scenario(
    flag: Option<&str>,
    scenario_speed: Option<f64>,
    source: &str,
) -> Result<Vec<f64>> {
    match (flag, scenario_speed) {
        (Some(text), _) => parse_grid(text, "--speeds-kmh"),
        (None, Some(speed)) => Ok(vec![speed]),
        (None, None) => crate::load::located(
            source,
            Err(railnoise::Error::MissingKey {
                table: "(top level; or give --speeds-kmh)".to_string(),
                key: "speed_kmh".to_string(),
            }),
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_lists_and_single_values() {
        assert_eq!(parse_grid("10:200:10", "--speeds-kmh").unwrap().len(), 20);
        assert_eq!(
            parse_grid("25,50,100", "--loads-kn").unwrap(),
            vec![25.0, 50.0, 100.0]
        );
        assert_eq!(parse_grid("80", "--speeds-kmh").unwrap(), vec![80.0]);
        assert_eq!(parse_grid("0.1:0.3:0.1", "x").unwrap().len(), 3);
        for bad in [
            "",
            "a",
            "10:5:1",
            "10:20:0",
            "-5",
            "1:2",
            "1,,2",
            "nan",
            "1:1e9:1e-3",
        ] {
            assert!(parse_grid(bad, "--speeds-kmh").is_err(), "{bad}");
        }
    }

    fn message(text: &str) -> String {
        format!("{:#}", parse_grid(text, "--speeds-kmh").unwrap_err())
    }

    #[test]
    fn a_step_far_too_small_is_too_many_points() {
        for text in ["1:2:1e-300", "1:2:5e-324", "1:1e300:1", "10:200:0.0001"] {
            let message = message(text);
            assert!(message.contains("too many points"), "{text}: {message}");
            assert!(message.contains("at most 100000"), "{text}: {message}");
        }
    }

    #[test]
    fn the_largest_grid_allowed_is_accepted() {
        assert_eq!(parse_grid("1:100000:1", "x").unwrap().len(), MAX_POINTS);
        assert!(message("1:100001:1").contains("too many points"));
    }

    #[test]
    fn a_step_that_does_not_advance_is_refused() {
        // 1e16 + 1 rounds back to 1e16: the first two points would be equal.
        let message = message("1e16:10000000000000002:1");
        assert!(message.contains("too small to advance"), "{message}");
    }
}
