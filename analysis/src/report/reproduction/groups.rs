//! Runs grouped by mode and Re, in a fixed order with a fixed colour each, and the seed
//! statistics of a number over a group's runs.

use super::data::{Mode, RunData};

pub struct Group<'a> {
    pub mode: Mode,
    pub re: f64,
    pub runs: Vec<&'a RunData>,
    /// The group's colour in every figure.
    pub colour: (u8, u8, u8),
}

impl Group<'_> {
    pub fn label(&self) -> String {
        let n = self.runs.len();
        let seeds = format!("{n} seed{}", if n == 1 { "" } else { "s" });
        match self.mode {
            Mode::Colloid => format!("colloidal gel ({seeds})"),
            m => format!("{} Re {} ({seeds})", m.name(), self.re),
        }
    }
    /// The latest time every run of the group reached.
    pub fn common_end(&self) -> f64 {
        self.runs.iter().map(|r| r.last().time).fold(f64::INFINITY, f64::min)
    }
}

/// Colours: partial in blues and greens by Re, whole in orange, the colloidal gel in grey.
fn colour(mode: Mode, rank_in_mode: usize) -> (u8, u8, u8) {
    const PARTIAL: [(u8, u8, u8); 5] = [(31, 90, 200), (40, 160, 70), (140, 60, 170), (0, 150, 160), (200, 40, 90)];
    const WHOLE: [(u8, u8, u8); 3] = [(230, 120, 20), (170, 80, 0), (250, 170, 80)];
    match mode {
        Mode::Partial => PARTIAL[rank_in_mode % PARTIAL.len()],
        Mode::Whole => WHOLE[rank_in_mode % WHOLE.len()],
        Mode::Colloid => (120, 120, 120),
    }
}

/// The groups: for each mode, the Re with the most runs first (the main case), then by Re.
pub fn group(runs: &[RunData]) -> Vec<Group<'_>> {
    let mut groups: Vec<Group> = Vec::new();
    for r in runs {
        let key_re = if r.mode == Mode::Colloid { f64::NAN } else { r.re };
        match groups.iter_mut().find(|g| g.mode == r.mode && (g.re == key_re || (g.re.is_nan() && key_re.is_nan()))) {
            Some(g) => g.runs.push(r),
            None => groups.push(Group { mode: r.mode, re: key_re, runs: vec![r], colour: (0, 0, 0) }),
        }
    }
    groups.sort_by(|a, b| a.mode.cmp(&b.mode).then(b.runs.len().cmp(&a.runs.len())).then(a.re.total_cmp(&b.re)));
    let mut rank = std::collections::BTreeMap::<Mode, usize>::new();
    for g in &mut groups {
        let k = rank.entry(g.mode).or_default();
        g.colour = colour(g.mode, *k);
        *k += 1;
    }
    groups
}

/// "mean (min-max)" of the finite values, "mean" for one, "-" for none.
pub fn stat(values: &[f64], digits: usize) -> String {
    let v: Vec<f64> = values.iter().cloned().filter(|x| x.is_finite()).collect();
    match v.len() {
        0 => "-".into(),
        1 => format!("{:.*}", digits, v[0]),
        n => {
            let m = v.iter().sum::<f64>() / n as f64;
            let lo = v.iter().cloned().fold(f64::INFINITY, f64::min);
            let hi = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            format!("{m:.digits$} ({lo:.digits$}-{hi:.digits$})")
        }
    }
}

/// The mean over a group's runs of `value` at each time the runs share (same dump cadence).
pub fn mean_series(g: &Group, value: impl Fn(&super::data::FramePoint) -> f64) -> Vec<(f64, f64)> {
    let mut at = std::collections::BTreeMap::<i64, (f64, usize)>::new();
    for r in &g.runs {
        for f in &r.frames {
            let e = at.entry((f.time * 1e6).round() as i64).or_insert((0.0, 0));
            e.0 += value(f);
            e.1 += 1;
        }
    }
    let n = g.runs.len();
    // only times every run reached, so the mean does not jump where a seed ends
    at.into_iter().filter(|(_, (_, c))| *c == n).map(|(k, (s, c))| (k as f64 * 1e-6, s / c as f64)).collect()
}
