//! MSD(lag) from unwrapped positions, averaged over spheres and time origins.

use crate::io::dump::Frame;

/// Trajectories: per frame the step and unwrapped positions of the spheres (sorted by id).
pub struct Trajectories {
    pub steps: Vec<i64>,
    pub pos: Vec<Vec<[f64; 2]>>,
}

impl Trajectories {
    pub fn new() -> Trajectories {
        Trajectories { steps: Vec::new(), pos: Vec::new() }
    }

    /// Add a frame. Dumps without xu yu are unwrapped by the minimum image from the previous frame.
    pub fn push(&mut self, f: &Frame) -> Result<(), String> {
        if let Some(last) = self.pos.last() {
            if last.len() != f.len() {
                return Err(format!("frame of step {} has {} atoms, the first frame {}", f.step, f.len(), last.len()));
            }
        }
        let p = match (f.unwrapped, self.pos.last()) {
            (true, _) | (false, None) => f.pos.clone(),
            (false, Some(prev)) => prev
                .iter()
                .zip(&f.pos)
                .map(|(a, b)| {
                    let d = f.bx.delta(*a, *b);
                    [a[0] + d[0], a[1] + d[1]]
                })
                .collect(),
        };
        self.steps.push(f.step);
        self.pos.push(p);
        Ok(())
    }
}

impl Default for Trajectories {
    fn default() -> Self {
        Self::new()
    }
}

/// (lag in steps, MSD) for every lag between frames, frames equally spaced. At most about
/// `max_origins` time origins are used for each lag (evenly spaced).
pub fn msd(t: &Trajectories, max_origins: usize) -> Result<Vec<(i64, f64)>, String> {
    let nf = t.steps.len();
    if nf < 2 {
        return Err("MSD needs at least 2 frames".into());
    }
    let every = t.steps[1] - t.steps[0];
    if every <= 0 || t.steps.windows(2).any(|w| w[1] - w[0] != every) {
        return Err("MSD needs frames equally spaced in step".into());
    }
    let n = t.pos[0].len().max(1) as f64;
    let mut out = Vec::with_capacity(nf - 1);
    for lag in 1..nf {
        let origins = nf - lag;
        let stride = origins.div_ceil(max_origins.max(1)).max(1);
        let (mut sum, mut cnt) = (0.0, 0usize);
        for o in (0..origins).step_by(stride) {
            let (a, b) = (&t.pos[o], &t.pos[o + lag]);
            sum += a.iter().zip(b).map(|(p, q)| (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2)).sum::<f64>() / n;
            cnt += 1;
        }
        out.push((lag as i64 * every, sum / cnt as f64));
    }
    Ok(out)
}

/// Least-squares slope of log MSD against log lag (the MSD exponent).
pub fn loglog_slope(points: &[(f64, f64)]) -> f64 {
    let pts: Vec<(f64, f64)> = points.iter().filter(|p| p.0 > 0.0 && p.1 > 0.0).map(|p| (p.0.ln(), p.1.ln())).collect();
    crate::rheology::linear_fit(&pts).map_or(f64::NAN, |f| f.0)
}
