//! The one parameter struct of `fix lb/spinner`: every keyword, its unit, range and default,
//! validated in one place.
//!
//! The C++ shim only splits the argument list into keywords and numbers (LAMMPS's
//! `utils::numeric` gives LAMMPS's own error for a non-number); everything about which values
//! are allowed lives here, so the messages are the same from every caller and testable in Rust.

use crate::bridge::ffi::FixArgs;
use crate::lubrication::LubricationCutoffs;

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

/// Validated parameters of `fix lb/spinner`, in the LAMMPS unit system of the input.
#[derive(Clone, Debug, PartialEq)]
pub struct FixParams {
    /// `dx`: lattice spacing (length). Required, > 0.
    pub dx: f64,
    /// `density`: fluid mass density rho (mass/length^3). Required, > 0.
    pub density: f64,
    /// `viscosity`: dynamic viscosity eta (mass/(length time)). Required, > 0.
    pub viscosity: f64,
    /// `nevery`: one LB update every `nevery` DEM steps (dt_LB = nevery dt). Default 1, >= 1.
    pub nevery: u32,
    /// `torque Tx Ty Tz`: active torque on every sphere of the group, every step (torque).
    /// Default 0 0 0; any finite values.
    pub active_torque: [f64; 3],
    /// `solid superposition|nebb`: PSM solid operator. Default superposition.
    pub solid: SolidOperator,
    /// `weighting eps|nt`: PSM weighting B. Default eps: the paper's own scheme
    /// (`f_new = (1 - eps) f_fluid + eps f_solid`) and what LAMMPS-LBM-PSM computes. At the
    /// paper's tau = 0.68 and d = 4 dx it gives the Stokes torque to +5% where the
    /// Noble-Torczynski weighting gives -31% (tests/psm_sphere.rs).
    pub weighting: Weighting,
    /// `lubrication inner outer`: pairwise lubrication corrections for surface gaps below the
    /// outer cutoff, the gap held at the inner cutoff below it (lengths, 0 < inner < outer; the
    /// paper: inner 1e-3 d, outer dx). Equal spheres only. Default off.
    pub lubrication: Option<LubricationCutoffs>,
    /// `output N prefix Z`: every N steps, the fluid in the lattice plane nearest height Z
    /// (velocity, vorticity, solid fraction) to `prefix.<step>.csv`. Default off.
    pub output: Option<SliceOutput>,
    /// `vtk N prefix`: every N steps, the whole fluid to `prefix.<step>.vtk` (legacy VTK,
    /// for ParaView). Default off.
    pub vtk: Option<VtkOutput>,
    /// `model lb|drag gamma gamma_r`: hydrodynamic model. Default lb.
    pub model: Model,
}

/// The in-plane fluid slice, every `every` steps.
#[derive(Clone, Debug, PartialEq)]
pub struct SliceOutput {
    pub every: u32,
    pub prefix: String,
    /// Height of the plane (length); the nearest lattice plane is written.
    pub z: f64,
}

/// The full fluid field as VTK, every `every` steps.
#[derive(Clone, Debug, PartialEq)]
pub struct VtkOutput {
    pub every: u32,
    pub prefix: String,
}

fn output_interval(keyword: &str, every: i32, nevery: i32, prefix: &str) -> Result<u32, String> {
    if every < 1 || every % nevery.max(1) != 0 {
        return Err(format!(
            "fix lb/spinner {keyword} interval must be a positive multiple of nevery ({nevery}), got {every}"
        ));
    }
    if prefix.is_empty() {
        return Err(format!("fix lb/spinner {keyword} needs a file prefix"));
    }
    Ok(every as u32)
}

fn positive(name: &str, value: f64) -> Result<f64, String> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(format!("fix lb/spinner {name} must be a positive number, got {value}"))
    }
}

impl FixParams {
    /// Check the raw keyword values the shim parsed and build the parameter struct.
    pub fn from_args(args: &FixArgs) -> Result<FixParams, String> {
        if !args.has_dx {
            return Err("fix lb/spinner requires keyword dx (lattice spacing)".into());
        }
        if !args.has_density {
            return Err("fix lb/spinner requires keyword density (fluid mass density)".into());
        }
        if !args.has_viscosity {
            return Err("fix lb/spinner requires keyword viscosity (dynamic viscosity)".into());
        }
        let dx = positive("dx", args.dx)?;
        let density = positive("density", args.density)?;
        let viscosity = positive("viscosity", args.viscosity)?;
        if args.nevery < 1 {
            return Err(format!("fix lb/spinner nevery must be an integer >= 1, got {}", args.nevery));
        }
        if args.torque.iter().any(|t| !t.is_finite()) {
            return Err("fix lb/spinner torque components must be finite numbers".into());
        }
        let solid = match args.solid.as_str() {
            "" | "superposition" => SolidOperator::Superposition,
            "nebb" => SolidOperator::NonEquilibriumBounceBack,
            other => return Err(format!("fix lb/spinner solid must be superposition or nebb, got {other}")),
        };
        let weighting = match args.weighting.as_str() {
            "nt" => Weighting::NobleTorczynski,
            "" | "eps" => Weighting::SolidFraction,
            other => return Err(format!("fix lb/spinner weighting must be nt or eps, got {other}")),
        };
        let lubrication = if args.has_lubrication {
            let inner = positive("lubrication inner cutoff", args.lub_inner)?;
            let outer = positive("lubrication outer cutoff", args.lub_outer)?;
            if inner >= outer {
                return Err(format!(
                    "fix lb/spinner lubrication inner cutoff ({inner}) must be smaller than the outer cutoff ({outer})"
                ));
            }
            Some(LubricationCutoffs { inner, outer })
        } else {
            None
        };
        let output = if args.has_output {
            let every = output_interval("output", args.output_every, args.nevery, &args.output_file)?;
            if !args.output_z.is_finite() {
                return Err("fix lb/spinner output height Z must be a number".into());
            }
            Some(SliceOutput { every, prefix: args.output_file.clone(), z: args.output_z })
        } else {
            None
        };
        let vtk = if args.has_vtk {
            let every = output_interval("vtk", args.vtk_every, args.nevery, &args.vtk_file)?;
            Some(VtkOutput { every, prefix: args.vtk_file.clone() })
        } else {
            None
        };
        let model = match args.model.as_str() {
            "lb" => Model::LatticeBoltzmann,
            "drag" => Model::Drag {
                gamma: non_negative("model drag gamma", args.drag_gamma)?,
                gamma_r: non_negative("model drag gamma_r", args.drag_gamma_r)?,
            },
            other => return Err(format!("fix lb/spinner model must be lb or drag, got {other}")),
        };
        if let Model::Drag { .. } = model {
            for (keyword, given) in [
                ("solid", !args.solid.is_empty()),
                ("weighting", !args.weighting.is_empty()),
                ("output", args.has_output),
                ("vtk", args.has_vtk),
            ] {
                if given {
                    return Err(format!(
                        "fix lb/spinner keyword {keyword} applies to model lb only, not to model drag"
                    ));
                }
            }
        }
        Ok(FixParams {
            dx,
            density,
            viscosity,
            nevery: args.nevery as u32,
            active_torque: args.torque,
            solid,
            weighting,
            lubrication,
            output,
            vtk,
            model,
        })
    }

    /// Kinematic viscosity nu = eta / rho (length^2/time).
    pub fn kinematic_viscosity(&self) -> f64 {
        self.viscosity / self.density
    }
}

fn non_negative(name: &str, value: f64) -> Result<f64, String> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(format!("fix lb/spinner {name} must be a number >= 0, got {value}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn args() -> FixArgs {
        FixArgs {
            has_dx: true,
            dx: 0.25,
            has_density: true,
            density: 1.0,
            has_viscosity: true,
            viscosity: 0.1,
            nevery: 10,
            torque: [0.0, 0.0, -1.0],
            solid: String::new(),
            weighting: String::new(),
            has_lubrication: false,
            lub_inner: 0.0,
            lub_outer: 0.0,
            has_output: false,
            output_every: 0,
            output_file: String::new(),
            output_z: 0.5,
            has_vtk: false,
            vtk_every: 0,
            vtk_file: String::new(),
            model: "lb".into(),
            drag_gamma: 0.0,
            drag_gamma_r: 0.0,
        }
    }

    #[test]
    fn defaults_validate() {
        let p = FixParams::from_args(&args()).unwrap();
        assert_eq!(p.nevery, 10);
        assert_eq!(p.solid, SolidOperator::Superposition);
        assert_eq!(p.weighting, Weighting::SolidFraction);
        assert!((p.kinematic_viscosity() - 0.1).abs() < 1e-15);
    }

    #[test]
    fn lubrication_cutoffs() {
        let mut a = args();
        a.has_lubrication = true;
        a.lub_inner = 0.001;
        a.lub_outer = 0.25;
        let p = FixParams::from_args(&a).unwrap();
        assert_eq!(p.lubrication, Some(LubricationCutoffs { inner: 0.001, outer: 0.25 }));
    }

    #[test]
    fn errors_name_the_keyword() {
        let cases: Vec<(Box<dyn Fn(&mut FixArgs)>, &str)> = vec![
            (Box::new(|a| a.dx = -1.0), "dx"),
            (Box::new(|a| a.has_dx = false), "dx"),
            (Box::new(|a| a.viscosity = 0.0), "viscosity"),
            (Box::new(|a| a.density = f64::NAN), "density"),
            (Box::new(|a| a.nevery = 0), "nevery"),
            (Box::new(|a| a.solid = "foo".into()), "solid"),
            (Box::new(|a| a.weighting = "foo".into()), "weighting"),
            (Box::new(|a| a.model = "foo".into()), "model"),
            (
                Box::new(|a| {
                    a.model = "drag".into();
                    a.solid = "nebb".into()
                }),
                "solid",
            ),
            (
                Box::new(|a| {
                    a.model = "drag".into();
                    a.drag_gamma = -1.0
                }),
                "gamma",
            ),
            (Box::new(|a| a.torque = [0.0, f64::INFINITY, 0.0]), "torque"),
            (
                Box::new(|a| {
                    a.has_lubrication = true;
                    a.lub_inner = 0.1;
                    a.lub_outer = 0.01
                }),
                "lubrication",
            ),
            (
                Box::new(|a| {
                    a.has_output = true;
                    a.output_every = 15;
                    a.output_file = "x".into()
                }),
                "multiple of nevery",
            ),
            (
                Box::new(|a| {
                    a.has_vtk = true;
                    a.vtk_every = 10;
                    a.vtk_file = String::new()
                }),
                "vtk needs a file prefix",
            ),
            (
                Box::new(|a| {
                    a.model = "drag".into();
                    a.has_output = true;
                    a.output_every = 10;
                    a.output_file = "x".into()
                }),
                "output applies to model lb only",
            ),
        ];
        for (mutate, word) in cases {
            let mut a = args();
            mutate(&mut a);
            let err = FixParams::from_args(&a).unwrap_err();
            assert!(err.contains(word), "error '{err}' should name '{word}'");
        }
    }
}
