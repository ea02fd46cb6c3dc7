//! A measured profile: a CSV file of distance \[m\] and height \[m\] (one column: both tracks; two
//! columns: left and right), interpolated linearly in distance and held beyond its ends.
//!
//! Format: one point per line, fields separated by commas; empty lines and lines starting with
//! `#` are skipped; the first other line may be a header (it is skipped when its first field is
//! not a number). Distances must increase strictly. Errors name the file and the line.

use super::jet::Jet;
use std::path::Path;

#[derive(Clone, Debug, PartialEq)]
pub struct MeasuredProfile {
    distance: Vec<f64>,
    /// heights per track, [left, right]
    height: [Vec<f64>; 2],
}

impl MeasuredProfile {
    /// Reads `path`; the message names the file and the line of the first problem.
    pub fn read(path: &Path) -> Result<MeasuredProfile, String> {
        let text = crate::csv_table::read_text(path, "the road profile file")?;
        MeasuredProfile::parse(&text).map_err(|e| format!("{}:{e}", path.display()))
    }

    /// Parses CSV text; errors start with the line number.
    pub fn parse(text: &str) -> Result<MeasuredProfile, String> {
        let mut profile = MeasuredProfile {
            distance: Vec::new(),
            height: [Vec::new(), Vec::new()],
        };
        let expected = "2 or 3 fields (distance, height[, right height])";
        for row in crate::csv_table::rows(text, 2..=3, expected)? {
            profile
                .push(&row.values)
                .map_err(|e| format!("{}: {e}", row.line))?;
        }
        if profile.distance.len() < 2 {
            return Err(format!(
                "{}: a road profile needs at least two points, found {}",
                text.lines().count(),
                profile.distance.len()
            ));
        }
        Ok(profile)
    }

    /// Appends the point (distance, height[, right height]) after checking that the distance
    /// increases.
    fn push(&mut self, values: &[f64]) -> Result<(), String> {
        if let Some(&last) = self.distance.last() {
            if values[0] <= last {
                return Err(format!(
                    "distances must increase: {} follows {last}",
                    values[0]
                ));
            }
        }
        self.distance.push(values[0]);
        self.height[0].push(values[1]);
        self.height[1].push(*values.last().unwrap());
        Ok(())
    }

    /// The smallest distance between two points of the profile \[m\] (infinite for one point).
    pub fn smallest_spacing(&self) -> f64 {
        self.distance
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min)
    }

    /// Height and slope at `x` on `track` (piecewise linear: h'' = h''' = 0 between points).
    pub fn jet(&self, track: usize, x: f64) -> Jet {
        let (d, h) = (&self.distance, &self.height[track]);
        if x <= d[0] {
            return Jet::constant(h[0]);
        }
        if x >= d[d.len() - 1] {
            return Jet::constant(h[h.len() - 1]);
        }
        let i = d.partition_point(|&v| v <= x) - 1;
        let slope = (h[i + 1] - h[i]) / (d[i + 1] - d[i]);
        Jet([h[i] + slope * (x - d[i]), slope, 0.0, 0.0])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_interpolates() {
        let p =
            MeasuredProfile::parse("# test\ndistance,height\n0,0\n2, 0.02\n\n4,0.00\n").unwrap();
        let j = p.jet(0, 1.0);
        assert!((j.0[0] - 0.01).abs() < 1e-15 && (j.0[1] - 0.01).abs() < 1e-15);
        assert_eq!(p.jet(1, 3.0).0[1], -0.01);
        assert_eq!(p.jet(0, -1.0), Jet::constant(0.0));
        assert_eq!(p.jet(0, 9.0), Jet::constant(0.0));
        let two = MeasuredProfile::parse("0,0,1\n1,1,0\n").unwrap();
        assert_eq!(two.jet(1, 0.5).0[0], 0.5);
        assert_eq!(two.jet(1, 0.5).0[1], -1.0);
    }

    #[test]
    fn errors_name_the_line() {
        let bad = [
            ("0,0\n1,x\n", "2: 'x' is not a number"),
            ("0,0\n0,1\n", "2: distances must increase"),
            ("0,0\n1,1,1\n", "2: the number of fields changes"),
            ("d,h\n0,0,0,0\n", "2: expected 2 or 3 fields"),
            ("0,0\n", "a road profile needs at least two points"),
            ("0,0\n1,inf\n", "2: 'inf' is not finite"),
        ];
        for (text, message) in bad {
            let err = MeasuredProfile::parse(text).unwrap_err();
            assert!(err.contains(message), "{text:?}: {err}");
        }
        let err = MeasuredProfile::read(Path::new("/nonexistent/road.csv")).unwrap_err();
        assert!(err.contains("/nonexistent/road.csv"), "{err}");
    }
}
