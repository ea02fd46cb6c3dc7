//! Parameter checks shared by the models: each error names the parameter.

/// `value` must be finite and > 0.
pub fn positive(name: &str, value: f64) -> Result<(), String> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(format!("{name} = {value} must be positive"))
    }
}

/// `value` must be finite and >= 0.
pub fn non_negative(name: &str, value: f64) -> Result<(), String> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(format!("{name} = {value} must be non-negative"))
    }
}

/// Hz from rad/s.
pub fn hz(omega: f64) -> f64 {
    omega / (2.0 * std::f64::consts::PI)
}
