//! Shock-absorber characteristics F(v) (section 26.7.1): v is the damper's velocity, positive in
//! jounce (compression), F its force, positive in compression, so that a dissipative damper has
//! F v >= 0. The chapter writes the force on the body with the extension velocity z' = -v:
//! F_chapter(z') = F(-z').
//!
//! Every characteristic but the linear one has a kink at v = 0: it is evaluated on one branch,
//! `side` = +1 (jounce) or -1 (rebound), continued smoothly across 0, and the integrator locates
//! v = 0 as an event (`crate::integrate::events`).

use std::path::Path;

use crate::csv_table;
use crate::models::checks::non_negative;

/// One shock absorber.
#[derive(Clone, Debug, PartialEq)]
pub enum Damper {
    /// F = c v.
    Linear { c: f64 },
    /// Eq. 26.131 (errata for Eq. 26.153: stiffer in rebound): F = c v (1 - mu sgn v), i.e.
    /// c (1 - mu) in jounce and c (1 + mu) in rebound.
    Bilinear { c: f64, mu: f64 },
    /// Eq. 26.130 with the second absorber of Fig. 26.41: F_chapter = -c z' - f_e - f_o with
    /// f_e + f_o = a sqrt|z'| (1 + sgn z') + b (|z'| - z'), i.e. F = (c - 2b) v in jounce and
    /// F = c v - 2a sqrt|v| in rebound (v < 0). The square root is replaced below the blow-off
    /// velocity v_b by the chord |v| / sqrt(v_b) (the bleed orifice before the valve opens):
    /// continuous at v_b, finite slope at 0; v_b = 0 is the chapter's law.
    Figure41 { c: f64, a: f64, b: f64, v_b: f64 },
    /// A measured characteristic, interpolated linearly (continuous).
    Table(DamperTable),
}

/// Fig. 26.41, first absorber: c = 3.25 kNs/m, mu = 0.3846.
pub const FIGURE_41_BILINEAR: Damper = Damper::Bilinear {
    c: 3250.0,
    mu: 0.3846,
};

/// Fig. 26.41, second absorber: c = 1000 Ns/m (printed "kNs/m": with f_o, f_e in N and v in m/s
/// the three terms are comparable only in Ns/m), a = 268.6 N (s/m)^0.5, b = 350 Ns/m.
pub const FIGURE_41_NONLINEAR: Damper = Damper::Figure41 {
    c: 1000.0,
    a: 268.6,
    b: 350.0,
    v_b: 0.0,
};

impl Damper {
    /// Checks the parameters; the message names the variable.
    pub fn validate(&self) -> Result<(), String> {
        match self {
            Damper::Linear { c } => non_negative("damping_coefficient", *c),
            Damper::Bilinear { c, mu } => {
                non_negative("damping_coefficient", *c)?;
                if !(mu.is_finite() && mu.abs() <= 1.0) {
                    return Err(format!(
                        "damper.asymmetry = {mu} must be within [-1, 1] (a damper that pushes in the direction of motion is not passive)"
                    ));
                }
                Ok(())
            }
            Damper::Figure41 { c, a, b, v_b } => {
                non_negative("damping_coefficient", *c)?;
                non_negative("damper.sqrt_coefficient", *a)?;
                non_negative("damper.linear_deviation", *b)?;
                non_negative("damper.blow_off_velocity", *v_b)?;
                if c - 2.0 * b < 0.0 {
                    return Err(format!(
                        "damping_coefficient = {c} must be at least 2 damper.linear_deviation = {} (the jounce slope c - 2b must not be negative)",
                        2.0 * b
                    ));
                }
                Ok(())
            }
            Damper::Table(_) => Ok(()),
        }
    }

    /// True when F has a kink at v = 0 (every characteristic but the linear one).
    pub fn kinked(&self) -> bool {
        !matches!(self, Damper::Linear { .. })
    }

    /// Number of kinks of F besides the branch change at v = 0 (`kinked`): the interior points
    /// of a table, the blow-off velocity -v_b of the Fig. 26.41 absorber. They split the
    /// velocities into `kinks() + 1` segments, on each of which F is one smooth law.
    pub fn kinks(&self) -> usize {
        match self {
            Damper::Figure41 { v_b, .. } if *v_b > 0.0 => 1,
            Damper::Table(table) => table.velocity.len() - 2,
            _ => 0,
        }
    }

    /// Velocity of kink `j` (increasing in `j`, `j < kinks()`).
    pub fn kink(&self, j: usize) -> f64 {
        match self {
            Damper::Figure41 { v_b, .. } => -v_b,
            Damper::Table(table) => table.velocity[j + 1],
            _ => unreachable!("no kink {j}"),
        }
    }

    /// The segment of velocity v: the number of kinks at or below it.
    pub fn segment_of(&self, v: f64) -> usize {
        match self {
            Damper::Table(table) => {
                let n = table.velocity.len();
                table.velocity[1..n - 1].partition_point(|&k| k <= v)
            }
            _ => (0..self.kinks()).filter(|&j| self.kink(j) <= v).count(),
        }
    }

    /// F(v) on branch `side` (+1 jounce, -1 rebound) and in `segment`, its law continued
    /// beyond the segment's ends (the mode of the event-locating integrator: smooth within
    /// the mode, the kinks are events).
    pub fn force_in(&self, v: f64, side: f64, segment: usize) -> f64 {
        match self {
            Damper::Linear { c } => c * v,
            Damper::Bilinear { c, mu } => c * v * (1.0 - mu * side),
            Damper::Figure41 { c, a, b, v_b } => {
                if side > 0.0 {
                    (c - 2.0 * b) * v
                } else if *v_b > 0.0 && segment == 1 {
                    // the chord |v| / sqrt(v_b) above -v_b (bleed orifice)
                    c * v + 2.0 * a * v / v_b.sqrt()
                } else {
                    c * v + 2.0 * a * v.signum() * v.abs().sqrt()
                }
            }
            Damper::Table(table) => table.line(segment, v),
        }
    }

    /// F(v) on branch `side` (+1 jounce, -1 rebound).
    pub fn force(&self, v: f64, side: f64) -> f64 {
        self.force_in(v, side, self.segment_of(v))
    }

    /// F(v) on the branch of v's own sign.
    pub fn force_at(&self, v: f64) -> f64 {
        self.force(v, if v >= 0.0 { 1.0 } else { -1.0 })
    }
}

/// A measured force-velocity characteristic: a CSV file of velocity \[m/s\] (positive in jounce)
/// and force \[N\] (positive in compression), as `crate::road::measured` reads road files: one
/// point per line, `#` comments and empty lines skipped, an optional header. Velocities must
/// increase strictly, forces must not decrease (a passive damper), and the force at zero
/// velocity must be 0. Linear between points and continued linearly beyond the ends.
#[derive(Clone, Debug, PartialEq)]
pub struct DamperTable {
    velocity: Vec<f64>,
    force: Vec<f64>,
}

impl DamperTable {
    /// Reads `path`; the message names the file and the line of the first problem.
    pub fn read(path: &Path) -> Result<DamperTable, String> {
        let text = csv_table::read_text(path, "the damper table")?;
        DamperTable::parse(&text).map_err(|e| format!("damper table {}:{e}", path.display()))
    }

    /// Parses CSV text; errors start with the line number.
    pub fn parse(text: &str) -> Result<DamperTable, String> {
        let mut table = DamperTable {
            velocity: Vec::new(),
            force: Vec::new(),
        };
        for row in csv_table::rows(text, 2..=2, "2 fields (velocity, force)")? {
            table
                .push([row.values[0], row.values[1]])
                .map_err(|e| format!("{}: {e}", row.line))?;
        }
        let lines = text.lines().count();
        if table.velocity.len() < 2 {
            return Err(format!(
                "{lines}: a damper table needs at least two points, found {}",
                table.velocity.len()
            ));
        }
        let at_rest = table.force(0.0);
        if at_rest.abs() > 1e-9 * table.scale() {
            return Err(format!(
                "{lines}: the force at zero velocity is {at_rest} N, it must be 0 (a damper at rest pushes nothing)"
            ));
        }
        Ok(table)
    }

    /// Appends the point (velocity, force) after checking that the table stays monotone.
    fn push(&mut self, values: [f64; 2]) -> Result<(), String> {
        if let (Some(&v), Some(&f)) = (self.velocity.last(), self.force.last()) {
            if values[0] <= v {
                return Err(format!(
                    "velocities must increase: {} follows {v}",
                    values[0]
                ));
            }
            if values[1] < f {
                return Err(format!(
                    "forces must not decrease (a passive damper): {} N follows {f} N",
                    values[1]
                ));
            }
        }
        self.velocity.push(values[0]);
        self.force.push(values[1]);
        Ok(())
    }

    fn scale(&self) -> f64 {
        self.force.iter().fold(1.0f64, |m, f| m.max(f.abs()))
    }

    /// Linear interpolation, continued linearly beyond the ends.
    pub fn force(&self, v: f64) -> f64 {
        let x = &self.velocity;
        let i = (x.partition_point(|&p| p <= v).max(1) - 1).min(x.len() - 2);
        self.line(i, v)
    }

    /// The line through points `i` and `i + 1` at v (`i` clamped to the table).
    fn line(&self, i: usize, v: f64) -> f64 {
        let (x, y) = (&self.velocity, &self.force);
        let i = i.min(x.len() - 2);
        y[i] + (y[i + 1] - y[i]) / (x[i + 1] - x[i]) * (v - x[i])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bilinear_is_stiffer_in_rebound() {
        let d = Damper::Bilinear { c: 1000.0, mu: 0.2 };
        assert_eq!(d.force_at(1.0), 800.0);
        assert_eq!(d.force_at(-1.0), -1200.0);
    }

    /// Fig. 26.41b at 1 m/s: 300 N in jounce, 1000 + 537.2 N in rebound; blow-off keeps it
    /// continuous at v_b.
    #[test]
    fn figure_41_second_absorber() {
        let d = FIGURE_41_NONLINEAR;
        assert!((d.force_at(1.0) - 300.0).abs() < 1e-12);
        assert!((d.force_at(-1.0) + 1537.2).abs() < 1e-9);
        assert!((d.force_at(-0.25) + 250.0 + 268.6).abs() < 1e-9);
        let b = Damper::Figure41 {
            c: 1000.0,
            a: 268.6,
            b: 350.0,
            v_b: 0.04,
        };
        let (below, above) = (b.force_at(-0.04 + 1e-12), b.force_at(-0.04 - 1e-12));
        assert!((below - above).abs() < 1e-6, "{below} {above}");
        assert!((b.force_at(-0.01) - (-10.0 - 2.0 * 268.6 * 0.01 / 0.2)).abs() < 1e-9);
    }

    #[test]
    fn table_interpolates_and_extrapolates() {
        let t =
            DamperTable::parse("# v, F\nvelocity,force\n-1,-2000\n0,0\n0.5,400\n1,600\n").unwrap();
        assert_eq!(t.force(0.25), 200.0);
        assert_eq!(t.force(-0.5), -1000.0);
        assert_eq!(t.force(2.0), 1000.0);
        assert_eq!(t.force(-2.0), -4000.0);
    }

    #[test]
    fn table_errors_name_the_line() {
        let bad = [
            ("-1,-1\n0,0\n1,x\n", "3: 'x' is not a number"),
            ("-1,-1\n1,1\n0.5,2\n", "3: velocities must increase"),
            ("-1,-1\n0,0\n1,-0.5\n", "3: forces must not decrease"),
            ("-1,-1\n0,0,0\n", "2: expected 2 fields"),
            ("0,0\n", "a damper table needs at least two points"),
            ("-1,-1\n1,3\n", "the force at zero velocity is 1 N"),
        ];
        for (text, message) in bad {
            let err = DamperTable::parse(text).unwrap_err();
            assert!(err.contains(message), "{text:?}: {err}");
        }
        let err = DamperTable::read(Path::new("/nonexistent/damper.csv")).unwrap_err();
        assert!(err.contains("/nonexistent/damper.csv"), "{err}");
    }
}
