//! The one parameter struct of `fix lb/spinner`: every keyword, its unit, range and default
//! (`impl Default`), parsed and validated in one place from the fix's argument tail.
//!
//! The C++ shim hands over the words after `fix ID group lb/spinner` unchanged; every message
//! about a keyword or value comes from here, names the keyword and shows the value as typed.

use crate::error::{fmt_g, Error, Result};
use crate::fix_error;
use crate::lattice::{Arithmetic, Precision};
use std::collections::HashSet;

/// How the spheres' hydrodynamic force and torque are computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Model {
    /// The D3Q19 lattice-Boltzmann fluid with partially saturated cells.
    LatticeBoltzmann,
    /// Free-draining drag `F = -gamma v`, `T = -gamma_r omega`, computed in Rust from the sphere
    /// data the fix hands over. No fluid: it checks the LAMMPS <-> Rust data path and serves
    /// quick dry runs of an input. Units: force/velocity and torque/angular velocity.
    Drag { gamma: f64, gamma_r: f64 },
}

/// Which part of its hydrodynamic load a sphere keeps between LB updates (`held_loads`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HeldLoads {
    /// The whole load of the last LB update: the sum over every node the sphere covers, on
    /// every rank and on both sides of every periodic boundary. The physics.
    Whole,
    /// A control that reproduces how LAMMPS-LBM-PSM (fix_LBM_PSM.cpp as released) holds the
    /// loads: on LB steps every sphere gets its whole load; between them only the part from
    /// the nodes inside its owner's sub-domain on the centre's side of every periodic
    /// boundary. The sub-domains are the ranks' (`None`), or `Some([px, py])`: the box split
    /// into px by py equal blocks of whole lattice planes, the same on any rank count.
    Partial(Option<[u32; 2]>),
}

/// Validated parameters of `fix lb/spinner`, in the LAMMPS unit system of the input.
#[derive(Clone, Debug, PartialEq)]
pub struct FixParams {
    /// `dx`: lattice spacing (length). Required, > 0.
    pub dx: f64,
    /// `density`: fluid mass density rho (mass/length^3). Required, > 0.
    pub density: f64,
    /// `viscosity`: dynamic viscosity eta (mass/(length time)). Required, > 0.
    pub viscosity: f64,
    /// `nevery`: one LB update every `nevery` DEM steps (dt_LB = nevery dt). Default 1,
    /// 1 to 2^31 - 1 (LAMMPS's `Fix::nevery` is an int).
    pub nevery: u32,
    /// `torque Tx Ty Tz`: active torque on every sphere of the group, every step (torque).
    /// Default 0 0 0; finite values, or per component `v_name`, an equal- or atom-style
    /// variable the shim evaluates every step (per-type or per-atom torques, e.g. a mixture of
    /// counter-rotating spinners); such a component reads 0 here.
    pub active_torque: [f64; 3],
    /// The variable names of the `torque` components given as `v_name` (without `v_`).
    pub torque_variables: [Option<String>; 3],
    /// `solid superposition|nebb`: PSM solid operator. Default superposition.
    pub solid: SolidOperator,
    /// `weighting eps|nt`: PSM weighting B. Default eps: the paper's own scheme
    /// (`f_new = (1 - eps) f_fluid + eps f_solid`) and what LAMMPS-LBM-PSM computes. At the
    /// paper's tau = 0.68 and d = 4 dx it gives the Stokes torque to +5% where the
    /// Noble-Torczynski weighting gives -31% (tests/psm_sphere.rs).
    pub weighting: Weighting,
    /// `lubrication inner outer`: pairwise lubrication corrections for surface gaps below the
    /// outer cutoff, the gap held at the inner cutoff below it (lengths, 0 < inner < outer; the
    /// paper: inner 1e-3 d, outer dx). Equal spheres only. Default off. The corrections take
    /// their cutoffs from `crate::lubrication::LubricationCutoffs::of`.
    pub lubrication: Option<[f64; 2]>,
    /// `lubrication/tangential h_sliding h_rotation`: outer cutoffs of the sliding (Y^A) and
    /// rotation (Y^C) corrections (lengths, inner < h <= outer; the coupling terms take the
    /// smaller), where each mode's correction starts from zero, so that it adds only what the
    /// lattice leaves out (Nguyen & Ladd's choice of cutoff per mode; docs/LUBRICATION.md gives
    /// 0.075 d and 0.05 d, i.e. 0.3 dx and 0.2 dx, for d = 4 dx at tau = 0.68). Needs
    /// `lubrication`. Default: both equal to the outer cutoff (the paper's model).
    pub lubrication_tangential: Option<[f64; 2]>,
    /// `lubrication/wall yes|no`: also the sphere-wall corrections (Goldman, Cox & Brenner 1967)
    /// at the walls zlo and zhi, with the cutoffs of `lubrication`. Needs `lubrication` and a
    /// non-periodic z boundary. Default no (the paper applies none).
    pub lubrication_wall: bool,
    /// `output N prefix Z`: every N steps (a multiple of nevery), the fluid at height Z (inside
    /// the box) to `prefix.<step>.csv`. Default off.
    pub output: Option<SliceOutput>,
    /// `vtk N prefix`: every N steps (a multiple of nevery), the whole fluid to
    /// `prefix.<step>.vtk` (legacy VTK, for ParaView). Default off.
    pub vtk: Option<VtkOutput>,
    /// `stiffness K`: the pair style's contact stiffness (force/length), > 0. Used for the
    /// contact time sqrt(m/K) in the setup table and the timescale checks there. Default unset.
    pub stiffness: Option<f64>,
    /// `model lb|drag gamma gamma_r`: hydrodynamic model. Default lb.
    pub model: Model,
    /// `precision double|single`: storage of the populations. Single stores f_i - w_i as f32
    /// (half the memory traffic of the sweep; every computation stays in double unless
    /// `arithmetic single`); its effect on alpha, drag, Poiseuille flow and mass drift is in
    /// docs/RESULTS.md. Default double.
    pub precision: Precision,
    /// `arithmetic double|single`: how the sweep computes single-precision populations. Double
    /// widens each stored value and computes in f64; single computes in f32, twice the nodes per
    /// vector (the paper-size sweep 17-35% faster without spheres and 8-17% with them, measured
    /// in one process), with the density's deviation kept apart so that the small deviations
    /// keep their digits. Single needs `precision single` and `solid superposition`; its effect
    /// on Couette flow, alpha, drag and mass drift is in docs/RESULTS.md. Default double.
    pub arithmetic: Arithmetic,
    /// `map_tolerance T`: how far a sphere may move (along each axis, in lattice spacings dx)
    /// from where its solid fractions were computed before they are computed again, 0 to 0.5.
    /// Default 0: every sphere that moved at all is mapped again, and the fluid is the same to
    /// the bit as with a fresh mapping every LB step. Above 0, fractions lag their sphere by up
    /// to T: drag and torque of a moving sphere change by about 4e-3 T (relative, T in dx;
    /// docs/RESULTS.md), and restarts and runs on other rank counts agree only to that level
    /// (each rank and each restart maps afresh).
    pub map_tolerance: f64,
    /// `held_loads whole | partial [Px Py]`: the load a sphere keeps between LB updates.
    /// Default whole; partial reproduces LAMMPS-LBM-PSM's held loads as a control, not as
    /// physics (docs/GELATION.md). Px, Py: integers from 1 that split the lattice into whole
    /// planes. Model lb only.
    pub held_loads: HeldLoads,
}

impl Default for FixParams {
    /// The defaults of every optional keyword; `dx`, `density` and `viscosity` have none (the
    /// parser requires them) and are NaN here.
    fn default() -> FixParams {
        FixParams {
            dx: f64::NAN,
            density: f64::NAN,
            viscosity: f64::NAN,
            nevery: 1,
            active_torque: [0.0; 3],
            torque_variables: [None, None, None],
            solid: SolidOperator::Superposition,
            weighting: Weighting::SolidFraction,
            lubrication: None,
            lubrication_tangential: None,
            lubrication_wall: false,
            output: None,
            vtk: None,
            stiffness: None,
            model: Model::LatticeBoltzmann,
            precision: Precision::Double,
            arithmetic: Arithmetic::Double,
            map_tolerance: 0.0,
            held_loads: HeldLoads::Whole,
        }
    }
}

/// The in-plane fluid slice, every `every` steps.
#[derive(Clone, Debug, PartialEq)]
pub struct SliceOutput {
    pub every: u32,
    pub prefix: String,
    /// Height of the slice (length), interpolated between the two lattice planes around it.
    pub z: f64,
}

/// The full fluid field as VTK, every `every` steps.
#[derive(Clone, Debug, PartialEq)]
pub struct VtkOutput {
    pub every: u32,
    pub prefix: String,
}

/// One keyword of the fix: its name, its values (how many, of what kind and range), its default
/// and where it applies, each written once. Parsing, the checks of what applies to which model
/// and what needs what, and the README's keyword table (tested against it) come from `KEYWORDS`;
/// the meaning of each keyword is on its field of `FixParams`.
#[derive(Clone, Copy, Debug)]
pub struct Keyword {
    pub name: &'static str,
    /// Values it takes (`model drag` takes 3, `held_loads partial` 1 or 3: `values_after`).
    pub values: usize,
    /// The values' kind and range, as the README's table shows them.
    pub kind: &'static str,
    /// The default: "required", a value as typed (what `impl Default` holds), or a word such
    /// as "off" or "unset".
    pub default: &'static str,
    /// Model lb only (refused with model drag).
    pub lb_only: bool,
    /// A keyword it needs beside it.
    pub needs: Option<&'static str>,
}

const fn kw(name: &'static str, values: usize, kind: &'static str, default: &'static str) -> Keyword {
    Keyword { name, values, kind, default, lb_only: false, needs: None }
}

const fn lb(name: &'static str, values: usize, kind: &'static str, default: &'static str) -> Keyword {
    Keyword { lb_only: true, ..kw(name, values, kind, default) }
}

const fn lub(name: &'static str, values: usize, kind: &'static str, default: &'static str) -> Keyword {
    Keyword { needs: Some("lubrication"), ..kw(name, values, kind, default) }
}

/// Every keyword of `fix lb/spinner`, in the README's order.
pub const KEYWORDS: &[Keyword] = &[
    kw("dx", 1, "length > 0", "required"),
    kw("density", 1, "mass/length^3 > 0", "required"),
    kw("viscosity", 1, "mass/(length time) > 0", "required"),
    kw("nevery", 1, "integer 1 to 2147483647", "1"),
    kw("torque", 3, "Tx Ty Tz (torque); each a number or `v_name`", "0 0 0"),
    lb("solid", 1, "`superposition` or `nebb`", "superposition"),
    lb("weighting", 1, "`eps` or `nt`", "eps"),
    kw("lubrication", 2, "inner outer (lengths)", "off"),
    lub("lubrication/tangential", 2, "h_s h_r (lengths)", "both = outer"),
    lub("lubrication/wall", 1, "`yes` or `no`", "no"),
    lb("output", 3, "N prefix Z", "off"),
    lb("vtk", 2, "N prefix", "off"),
    kw("stiffness", 1, "K (force/length) > 0", "unset"),
    lb("precision", 1, "`double` or `single`", "double"),
    lb("arithmetic", 1, "`double`, or `single` with `precision single`", "double"),
    lb("map_tolerance", 1, "T (lattice spacings), 0 to 0.5", "0"),
    lb("held_loads", 1, "`whole`, or `partial` with optional `Px Py` (integers >= 1)", "whole"),
    kw("model", 1, "`lb` or `drag gamma gamma_r`", "lb"),
];

fn keyword(name: &str) -> Option<&'static Keyword> {
    KEYWORDS.iter().find(|k| k.name == name)
}

/// The values keyword `key` takes when `rest` follows it: `model drag` takes gamma and gamma_r,
/// `held_loads partial` an optional Px Py (a word after it that is no keyword starts them).
fn values_after(key: &Keyword, rest: &[&str]) -> usize {
    match (key.name, rest) {
        ("model", ["drag", ..]) => 3,
        ("held_loads", ["partial", next, ..]) if keyword(next).is_none() => 3,
        _ => key.values,
    }
}

/// One of the words `options` names, as `key`'s value.
fn choice<T: Copy, const N: usize>(key: &str, text: &str, options: [(&str, T); N]) -> Result<T> {
    match options.iter().find(|(word, _)| *word == text) {
        Some(&(_, value)) => Ok(value),
        None => {
            let words: Vec<&str> = options.iter().map(|(w, _)| *w).collect();
            Err(fix_error!("{key} must be {}, got {text}", words.join(" or ")))
        }
    }
}

/// A real number as typed, finite.
fn number(what: &str, text: &str) -> Result<f64> {
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(fix_error!("{what} must be a finite number, got {text}")),
        Err(_) => Err(fix_error!("{what}: expected a number, got '{text}'")),
    }
}

fn positive(what: &str, text: &str) -> Result<f64> {
    let v = number(what, text)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(fix_error!("{what} must be a positive number, got {text}"))
    }
}

fn non_negative(what: &str, text: &str) -> Result<f64> {
    let v = number(what, text)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(fix_error!("{what} must be a number >= 0, got {text}"))
    }
}

/// An integer from 1 to 2^31 - 1 (a LAMMPS int), as typed.
fn count(what: &str, text: &str) -> Result<u32> {
    let max = i32::MAX as i64;
    match text.parse::<i64>() {
        Ok(v) if (1..=max).contains(&v) => Ok(v as u32),
        _ if text.parse::<f64>().is_ok() || text.trim_start_matches('-').chars().all(|c| c.is_ascii_digit()) => {
            Err(fix_error!("{what} must be an integer from 1 to {max}, got {text}"))
        }
        _ => Err(fix_error!("{what}: expected an integer, got '{text}'")),
    }
}

fn output_interval(keyword: &str, text: &str, nevery: u32) -> Result<u32> {
    let every = count(&format!("{keyword} interval"), text)?;
    if every % nevery != 0 {
        return Err(fix_error!("{keyword} interval must be a positive multiple of nevery ({nevery}), got {text}"));
    }
    Ok(every)
}

/// A prefix of output files (`prefix.<step>.csv`): it must end in a file name, not be empty
/// or a directory (which would write hidden files `.<step>.csv`).
fn file_prefix(keyword: &str, prefix: &str) -> Result<()> {
    if prefix.is_empty() || prefix.ends_with('/') {
        return Err(fix_error!("{keyword} prefix must end in a file name (files are prefix.<step>), got '{prefix}'"));
    }
    Ok(())
}

/// `model lb` or `model drag gamma gamma_r`.
fn model_of(v: &[&str]) -> Result<Model> {
    match v[0] {
        "lb" => Ok(Model::LatticeBoltzmann),
        "drag" => Ok(Model::Drag {
            gamma: non_negative("model drag gamma", v[1])?,
            gamma_r: non_negative("model drag gamma_r", v[2])?,
        }),
        other => Err(fix_error!("model must be lb or drag, got {other}")),
    }
}

/// `held_loads whole`, `partial` or `partial Px Py`.
fn held_loads_of(v: &[&str]) -> Result<HeldLoads> {
    match v {
        ["whole"] => Ok(HeldLoads::Whole),
        ["partial"] => Ok(HeldLoads::Partial(None)),
        ["partial", px, py] => {
            Ok(HeldLoads::Partial(Some([count("held_loads partial Px", px)?, count("held_loads partial Py", py)?])))
        }
        [other, ..] => Err(fix_error!("held_loads must be whole or partial [Px Py], got {other}")),
        [] => unreachable!("held_loads has a value"),
    }
}

/// Whether the sweep can compute in `arithmetic` with populations stored in `precision` and
/// solid operator `solid`: f32 arithmetic needs single storage and the superposition operator
/// (the fix refuses the rest at parsing, `LbFluid::set_arithmetic` for any fluid).
pub fn arithmetic_fits(arithmetic: Arithmetic, precision: Precision, solid: SolidOperator) -> Result<()> {
    if arithmetic == Arithmetic::Single {
        if precision != Precision::Single {
            return Err(fix_error!("arithmetic single needs precision single (f32 arithmetic of f32 storage)"));
        }
        if solid != SolidOperator::Superposition {
            return Err(fix_error!(
                "arithmetic single needs solid superposition (nebb collides each covered node in f64)"
            ));
        }
    }
    Ok(())
}

impl FixParams {
    /// Parse the fix's arguments after `fix ID group-ID lb/spinner`.
    pub fn parse<S: AsRef<str>>(args: &[S]) -> Result<FixParams> {
        let words: Vec<&str> = args.iter().map(|s| s.as_ref()).collect();
        // pass 1: split into keywords and their values, refuse unknown, short and repeated ones
        let mut given: Vec<(&str, &[&str])> = Vec::new();
        let mut seen = HashSet::new();
        let mut i = 0;
        while i < words.len() {
            let key = words[i];
            let spec = keyword(key).ok_or_else(|| Error::UnknownKeyword(key.to_string()))?;
            let n = values_after(spec, &words[i + 1..]);
            if i + n >= words.len() {
                let plural = if n == 1 { "value" } else { "values" };
                return Err(Error::Syntax(format!("keyword {key} needs {n} {plural}")));
            }
            if !seen.insert(key) {
                return Err(Error::Syntax(format!("keyword {key} is given twice")));
            }
            given.push((key, &words[i + 1..i + 1 + n]));
            i += n + 1;
        }
        for spec in KEYWORDS.iter().filter(|k| k.default == "required") {
            if !seen.contains(spec.name) {
                return Err(fix_error!("requires keyword {} ({})", spec.name, spec.kind));
            }
        }
        // pass 2: values; nevery first, since output intervals are checked against it
        let mut p = FixParams::default();
        if let Some((_, v)) = given.iter().find(|(k, _)| *k == "nevery") {
            p.nevery = count("nevery", v[0])?;
        }
        for &(key, v) in &given {
            p.set(key, v)?;
        }
        for spec in KEYWORDS.iter().filter(|k| seen.contains(k.name)) {
            if let Some(need) = spec.needs.filter(|n| !seen.contains(n)) {
                return Err(fix_error!("keyword {} needs keyword {need} (its cutoffs)", spec.name));
            }
            if spec.lb_only && !p.has_fluid() {
                return Err(fix_error!("keyword {} applies to model lb only, not to model drag", spec.name));
            }
        }
        arithmetic_fits(p.arithmetic, p.precision, p.solid)?;
        if let (Some([inner, outer]), Some([sliding, rotation])) = (p.lubrication, p.lubrication_tangential) {
            for (what, h) in [("sliding", sliding), ("rotation", rotation)] {
                if h <= inner || h > outer {
                    return Err(fix_error!(
                        "lubrication/tangential {what} cutoff ({}) must be above the inner cutoff ({}) and at most \
                         the outer cutoff ({})",
                        fmt_g(h),
                        fmt_g(inner),
                        fmt_g(outer)
                    ));
                }
            }
        }
        Ok(p)
    }

    /// Set keyword `key` from its values `v` (checked against `nevery` where it matters).
    fn set(&mut self, key: &str, v: &[&str]) -> Result<()> {
        match key {
            "dx" => self.dx = positive("dx", v[0])?,
            "density" => self.density = positive("density", v[0])?,
            "viscosity" => self.viscosity = positive("viscosity", v[0])?,
            "nevery" => {}
            "torque" => {
                for k in 0..3 {
                    match v[k].strip_prefix("v_") {
                        Some("") => return Err(fix_error!("torque: variable name missing after v_")),
                        Some(name) => self.torque_variables[k] = Some(name.to_string()),
                        None => self.active_torque[k] = number("torque", v[k])?,
                    }
                }
            }
            "solid" => {
                use SolidOperator::*;
                self.solid = choice(key, v[0], [("superposition", Superposition), ("nebb", NonEquilibriumBounceBack)])?
            }
            "weighting" => {
                self.weighting =
                    choice(key, v[0], [("nt", Weighting::NobleTorczynski), ("eps", Weighting::SolidFraction)])?
            }
            "lubrication" => {
                let inner = positive("lubrication inner cutoff", v[0])?;
                let outer = positive("lubrication outer cutoff", v[1])?;
                if inner >= outer {
                    return Err(fix_error!(
                        "lubrication inner cutoff ({}) must be smaller than the outer cutoff ({})",
                        v[0],
                        v[1]
                    ));
                }
                self.lubrication = Some([inner, outer]);
            }
            "lubrication/tangential" => {
                let sliding = positive("lubrication/tangential sliding cutoff", v[0])?;
                let rotation = positive("lubrication/tangential rotation cutoff", v[1])?;
                self.lubrication_tangential = Some([sliding, rotation]);
            }
            "lubrication/wall" => self.lubrication_wall = choice(key, v[0], [("yes", true), ("no", false)])?,
            "output" => {
                let every = output_interval("output", v[0], self.nevery)?;
                file_prefix("output", v[1])?;
                let z = number("output height Z", v[2])?;
                self.output = Some(SliceOutput { every, prefix: v[1].to_string(), z });
            }
            "vtk" => {
                let every = output_interval("vtk", v[0], self.nevery)?;
                file_prefix("vtk", v[1])?;
                self.vtk = Some(VtkOutput { every, prefix: v[1].to_string() });
            }
            "stiffness" => self.stiffness = Some(positive("stiffness", v[0])?),
            "map_tolerance" => {
                self.map_tolerance = non_negative("map_tolerance", v[0])?;
                if self.map_tolerance > 0.5 {
                    return Err(fix_error!("map_tolerance must be at most 0.5 (lattice spacings), got {}", v[0]));
                }
            }
            "model" => self.model = model_of(v)?,
            "precision" => {
                self.precision = choice(key, v[0], [("double", Precision::Double), ("single", Precision::Single)])?
            }
            "arithmetic" => {
                self.arithmetic = choice(key, v[0], [("double", Arithmetic::Double), ("single", Arithmetic::Single)])?
            }
            "held_loads" => self.held_loads = held_loads_of(v)?,
            _ => unreachable!("keyword {key} is in KEYWORDS"),
        }
        Ok(())
    }

    /// Kinematic viscosity nu = eta / rho (length^2/time).
    pub fn kinematic_viscosity(&self) -> f64 {
        self.viscosity / self.density
    }

    /// Whether the fix runs a fluid (model lb).
    pub fn has_fluid(&self) -> bool {
        self.model == Model::LatticeBoltzmann
    }
}

/// Which solid collision operator a partially saturated node uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolidOperator {
    /// Superposition operator (the paper's; Owen, Leonardi & Feng 2011, eq. 30 with
    /// `Omega^s_i = f^eq_i(rho,u_s) - f_i + (1 - 1/tau)(f_i - f^eq_i(rho,u))`).
    Superposition,
    /// Original non-equilibrium bounce-back operator of Noble & Torczynski (1998), eq. 9:
    /// `Omega^s_i = f_{-i} - f^eq_{-i}(rho,u) + f^eq_i(rho,u_s) - f_i`.
    NonEquilibriumBounceBack,
}

/// The weighting `B(eps, tau)` of the solid operator in a partially saturated node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Weighting {
    /// Noble & Torczynski (1998), eq. 8: `B = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2))`.
    NobleTorczynski,
    /// The linear choice `B = eps` (the paper's; the default).
    SolidFraction,
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASE: &str = "dx 0.25 density 1.0 viscosity 0.1 nevery 10 torque 0 0 -1";

    fn parse(text: &str) -> Result<FixParams> {
        FixParams::parse(&text.split_whitespace().collect::<Vec<_>>())
    }

    #[test]
    fn defaults_and_values() {
        let p = parse(BASE).unwrap();
        assert_eq!(p.nevery, 10);
        assert_eq!(p.active_torque, [0.0, 0.0, -1.0]);
        assert_eq!(p.solid, SolidOperator::Superposition);
        assert_eq!(p.weighting, Weighting::SolidFraction);
        assert_eq!(p.model, Model::LatticeBoltzmann);
        assert_eq!(p.precision, Precision::Double);
        assert_eq!(parse(&format!("{BASE} precision single")).unwrap().precision, Precision::Single);
        assert_eq!(p.arithmetic, Arithmetic::Double);
        let fast = parse(&format!("{BASE} precision single arithmetic single")).unwrap();
        assert_eq!((fast.precision, fast.arithmetic), (Precision::Single, Arithmetic::Single));
        assert_eq!(p.map_tolerance, 0.0);
        assert!((p.kinematic_viscosity() - 0.1).abs() < 1e-15);
        assert_eq!(parse(&format!("{BASE} map_tolerance 0.05")).unwrap().map_tolerance, 0.05);
        let p = parse(&format!("{BASE} lubrication 0.001 0.25 output 20 out/slice 0.5 stiffness 1e4")).unwrap();
        assert_eq!((p.lubrication, p.lubrication_tangential), (Some([0.001, 0.25]), None));
        assert!(!p.lubrication_wall);
        assert_eq!(p.output, Some(SliceOutput { every: 20, prefix: "out/slice".into(), z: 0.5 }));
        assert_eq!(p.stiffness, Some(1e4));
        let p = parse(&format!("{BASE} lubrication/wall yes lubrication/tangential 0.12 0.07 lubrication 0.001 0.25"))
            .unwrap();
        assert_eq!((p.lubrication, p.lubrication_tangential), (Some([0.001, 0.25]), Some([0.12, 0.07])));
        assert!(p.lubrication_wall);
        let p = parse("dx 0.25 density 1 viscosity 1 torque 0 0.5 v_tz").unwrap();
        assert_eq!(p.active_torque, [0.0, 0.5, 0.0]);
        assert_eq!(p.torque_variables, [None, None, Some("tz".to_string())]);
        assert_eq!(p.held_loads, HeldLoads::Whole);
        assert_eq!(parse(&format!("{BASE} held_loads whole")).unwrap().held_loads, HeldLoads::Whole);
        assert_eq!(parse(&format!("{BASE} held_loads partial")).unwrap().held_loads, HeldLoads::Partial(None));
        let p = parse(&format!("{BASE} held_loads partial map_tolerance 0.1")).unwrap();
        assert_eq!((p.held_loads, p.map_tolerance), (HeldLoads::Partial(None), 0.1));
        let p = parse(&format!("{BASE} held_loads partial 3 2 precision single")).unwrap();
        assert_eq!((p.held_loads, p.precision), (HeldLoads::Partial(Some([3, 2])), Precision::Single));
        let p = parse("dx 0.25 density 1 viscosity 1 model drag 2 0.5").unwrap();
        assert_eq!(p.model, Model::Drag { gamma: 2.0, gamma_r: 0.5 });
    }

    /// Every default the keyword table states as a value is what `impl Default` holds: giving
    /// it changes nothing.
    #[test]
    fn the_tables_defaults_are_the_defaults() {
        let base = "dx 0.25 density 1 viscosity 1 lubrication 0.001 0.25";
        let mut checked = 0;
        for k in KEYWORDS.iter().filter(|k| !["required", "off", "unset", "both = outer"].contains(&k.default)) {
            let given = parse(&format!("{base} {} {}", k.name, k.default));
            assert_eq!(given.unwrap(), parse(base).unwrap(), "keyword {} given its default {}", k.name, k.default);
            checked += 1;
        }
        assert_eq!(checked, 10);
    }

    #[test]
    fn an_empty_output_prefix_is_refused() {
        let words = ["dx", "0.25", "density", "1", "viscosity", "1", "output", "10", "", "0.5"];
        let err = FixParams::parse(&words).unwrap_err().to_string();
        assert!(err.contains("output prefix must end in a file name (files are prefix.<step>), got ''"), "{err}");
    }

    #[test]
    fn errors_name_the_keyword() {
        let cases = [
            ("dx -1 density 1 viscosity 1", "dx must be a positive number, got -1"),
            ("density 1 viscosity 1", "requires keyword dx"),
            ("dx abc density 1 viscosity 1", "dx: expected a number, got 'abc'"),
            ("dx 1e999 density 1 viscosity 1", "dx must be a finite number, got 1e999"),
            ("dx nan density 1 viscosity 1", "dx must be a finite number"),
            (&format!("{BASE} foo 1"), "Unknown fix lb/spinner keyword: foo"),
            (&format!("{BASE} nevery 2"), "keyword nevery is given twice"),
            ("dx 0.25 density 1 viscosity 1 nevery 0", "nevery must be an integer from 1 to 2147483647, got 0"),
            ("dx 0.25 density 1 viscosity 1 nevery 4294967297", "got 4294967297"),
            ("dx 0.25 density 1 viscosity 1 nevery 1000000000000", "got 1000000000000"),
            ("dx 0.25 density 1 viscosity 1 nevery 2.5", "nevery must be an integer"),
            ("dx 0.25 density 1 viscosity 1 nevery x", "nevery: expected an integer, got 'x'"),
            (&format!("{BASE} solid foo"), "solid must be superposition or nebb"),
            (&format!("{BASE} weighting foo"), "weighting must be nt or eps"),
            (&format!("{BASE} precision half"), "precision must be double or single, got half"),
            (&format!("{BASE} model drag 1 0 precision single"), "precision applies to model lb only"),
            (&format!("{BASE} arithmetic half"), "arithmetic must be double or single, got half"),
            (&format!("{BASE} arithmetic single"), "arithmetic single needs precision single"),
            (
                &format!("{BASE} precision single arithmetic single solid nebb"),
                "arithmetic single needs solid superposition",
            ),
            (&format!("{BASE} model drag 1 0 arithmetic double"), "arithmetic applies to model lb only"),
            (&format!("{BASE} model foo"), "model must be lb or drag"),
            (&format!("{BASE} model drag -1 0"), "model drag gamma must be a number >= 0"),
            (&format!("{BASE} model drag 1 0 solid nebb"), "solid applies to model lb only"),
            ("dx 0.25 density 1 viscosity 1 torque 0 inf 0", "torque must be a finite number"),
            (&format!("{BASE} lubrication 0.1 0.01"), "lubrication inner cutoff (0.1) must be smaller"),
            (&format!("{BASE} lubrication/wall yes"), "keyword lubrication/wall needs keyword lubrication"),
            (&format!("{BASE} lubrication 0.001 0.25 lubrication/wall on"), "must be yes or no, got on"),
            (&format!("{BASE} lubrication 0.001 0.25 lubrication/tangential 0.3 0.1"), "sliding cutoff (0.3) must be"),
            (&format!("{BASE} lubrication 0.001 0.25 lubrication/tangential 0.1 0.001"), "rotation cutoff (0.001)"),
            (&format!("{BASE} lubrication 0.001 0.25 lubrication/tangential 0.1"), "needs 2 values"),
            (&format!("{BASE} lubrication/tangential 0.1 0.1"), "needs keyword lubrication"),
            (&format!("{BASE} output 15 x 0.5"), "positive multiple of nevery (10), got 15"),
            (
                &format!("{BASE} output 10 out/ 0.5"),
                "output prefix must end in a file name (files are prefix.<step>), got 'out/'",
            ),
            (&format!("{BASE} vtk 10 dir/"), "vtk prefix must end in a file name"),
            (&format!("{BASE} vtk 0 x"), "vtk interval must be an integer"),
            (&format!("{BASE} model drag 1 0 output 10 x 0.5"), "output applies to model lb only"),
            ("dx 0.25 density 1 viscosity 1 torque 0 1", "keyword torque needs 3 values"),
            ("dx 0.25 density 1 viscosity 1 torque 0 0 v_", "variable name missing"),
            (&format!("{BASE} model drag 1"), "keyword model needs 3 values"),
            (&format!("{BASE} stiffness -3"), "stiffness must be a positive number"),
            (&format!("{BASE} map_tolerance -0.1"), "map_tolerance must be a number >= 0, got -0.1"),
            (&format!("{BASE} map_tolerance 0.7"), "map_tolerance must be at most 0.5 (lattice spacings), got 0.7"),
            (&format!("{BASE} model drag 1 0 map_tolerance 0.1"), "map_tolerance applies to model lb only"),
            (&format!("{BASE} held_loads half"), "held_loads must be whole or partial [Px Py], got half"),
            (&format!("{BASE} held_loads partial 0 2"), "held_loads partial Px must be an integer from 1 to"),
            (&format!("{BASE} held_loads partial 2 x"), "held_loads partial Py: expected an integer, got 'x'"),
            (&format!("{BASE} held_loads partial 2.5 2"), "held_loads partial Px must be an integer"),
            (&format!("{BASE} held_loads partial 2"), "keyword held_loads needs 3 values"),
            (&format!("{BASE} model drag 1 0 held_loads partial"), "held_loads applies to model lb only"),
        ];
        for (args, needle) in cases {
            let err = parse(args).unwrap_err().to_string();
            assert!(err.contains(needle), "'{args}': error '{err}' should contain '{needle}'");
        }
    }
}
