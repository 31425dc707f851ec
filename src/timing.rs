//! Where a run's time goes: wall-clock seconds per phase of the fix, accumulated over a run and
//! printed at its end (just before LAMMPS prints its own breakdown), slowest rank and average.

use std::time::Instant;

/// Seconds spent in each phase since the last reset, on this rank.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunTimes {
    /// LB updates (coupling calls) and DEM steps with lubrication.
    pub updates: u64,
    pub lubrication_steps: u64,
    /// Builds of the list of near pairs (`crate::lubrication::NearPairs`).
    pub lubrication_builds: u64,
    /// Mapping the spheres onto the lattice.
    pub map: f64,
    /// The LB updates whose mapping assembled the whole field on this rank (the first of a
    /// fix's life, and wherever many spheres changed nodes at once), and their mapping seconds.
    pub full_maps: u64,
    pub full_map: f64,
    /// Halo exchange of the populations.
    pub halo: f64,
    /// The stream-collide sweep.
    pub sweep: f64,
    /// Momentum sums onto the spheres, the fault check and the unit conversion.
    pub forces: f64,
    /// Fluid output (slices, VTK).
    pub output: f64,
    /// Lubrication corrections (every DEM step).
    pub lubrication: f64,
}

/// Run `f` and add its wall time to `acc`.
#[inline]
pub fn timed<T>(acc: &mut f64, f: impl FnOnce() -> T) -> T {
    let start = Instant::now();
    let out = f();
    *acc += start.elapsed().as_secs_f64();
    out
}

impl RunTimes {
    /// The phases as an array, in table order (for reductions over ranks).
    pub fn phases(&self) -> [f64; 6] {
        [self.map, self.halo, self.sweep, self.forces, self.output, self.lubrication]
    }

    /// The end-of-run table from the slowest rank's and the average phase times, with the
    /// shim's own per-step time (held loads and active torque), for a run of `steps` DEM steps.
    pub fn report(&self, slowest: &[f64; 6], average: &[f64; 6], shim: f64, steps: i64, nevery: u32) -> String {
        const NAMES: [&str; 6] = ["mapping", "halo exchange", "sweep", "forces", "fluid output", "lubrication"];
        let total: f64 = slowest.iter().sum::<f64>() + shim;
        let mut t = format!(
            "fix lb/spinner timing of this run ({steps} steps, {} LB updates at nevery {nevery}; seconds, \
             slowest rank / average):\n",
            self.updates
        );
        let percent = |v: f64| if total > 0.0 { 100.0 * v / total } else { 0.0 };
        for (k, name) in NAMES.iter().enumerate() {
            let per = match k {
                5 if self.lubrication_steps > 0 => {
                    format!(
                        "{:10.4} ms per DEM step ({} builds of the pair list on this rank)",
                        1e3 * slowest[k] / self.lubrication_steps as f64,
                        self.lubrication_builds
                    )
                }
                5 => String::new(),
                0 if self.full_maps > 0 && self.updates > self.full_maps => format!(
                    "{:10.4} ms per LB update ({} full on rank 0: {:.1} ms; the others {:.4} ms each)",
                    1e3 * slowest[k] / self.updates as f64,
                    self.full_maps,
                    1e3 * self.full_map,
                    1e3 * (slowest[k] - self.full_map).max(0.0) / (self.updates - self.full_maps) as f64
                ),
                _ if self.updates > 0 => format!("{:10.4} ms per LB update", 1e3 * slowest[k] / self.updates as f64),
                _ => String::new(),
            };
            t.push_str(&format!(
                "  {name:<28} {:10.4} {:10.4} {:5.1}% {per}\n",
                slowest[k],
                average[k],
                percent(slowest[k])
            ));
        }
        let per_step = if steps > 0 { 1e3 * shim / steps as f64 } else { 0.0 };
        t.push_str(&format!(
            "  {:<28} {:10.4} {:>10} {:5.1}% {per_step:10.4} ms per DEM step\n",
            "held loads, active torque",
            shim,
            "",
            percent(shim)
        ));
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn report_lists_every_phase_with_per_step_costs() {
        let times = RunTimes { updates: 10, lubrication_steps: 100, lubrication_builds: 3, ..Default::default() };
        let slowest = [0.1, 0.02, 0.5, 0.05, 0.0, 0.2];
        let report = times.report(&slowest, &slowest, 0.01, 100, 10);
        assert!(report.contains("100 steps, 10 LB updates at nevery 10"), "{report}");
        let sweep = report.lines().find(|l| l.contains("sweep")).unwrap();
        assert!(sweep.contains("50.0000 ms per LB update") && sweep.contains("56.8%"), "{sweep}");
        let lub = report.lines().find(|l| l.contains("lubrication")).unwrap();
        assert!(lub.contains("2.0000 ms per DEM step (3 builds of the pair list"), "{lub}");
        assert!(!report.lines().find(|l| l.contains("mapping")).unwrap().contains("full"), "{report}");
        // the first update's full mapping, 60 ms of the 100: the other 9 took 40 / 9 ms each
        let times = RunTimes { full_maps: 1, full_map: 0.06, ..times };
        let report = times.report(&slowest, &slowest, 0.01, 100, 10);
        let map = report.lines().find(|l| l.contains("mapping")).unwrap();
        assert!(
            map.contains("10.0000 ms per LB update (1 full on rank 0: 60.0 ms; the others 4.4444 ms each)"),
            "{map}"
        );
        let mut acc = 0.0;
        assert_eq!(timed(&mut acc, || 7), 7);
        assert!(acc >= 0.0);
    }
}
