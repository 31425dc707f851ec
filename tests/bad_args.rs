//! Every bad input of fix lb/spinner: a non-zero exit code and a LAMMPS error that names the
//! keyword or value at fault. Some cases also on 2 ranks, where an error must not hang.

mod common;
use common::*;

const FIX: &str = "fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 nevery 2 torque 0 0 -1 model drag 1 0.1";

fn input_with(fix: &str, edit: &dyn Fn(String) -> String) -> String {
    edit(granular_input(&[[1.0, 1.0, 0.5], [4.0, 4.0, 0.5]], fix, "", 2))
}

fn expect_error(name: &str, np: usize, input: &str, needle: &str) {
    let run = run_lammps(&scratch(&format!("bad_{name}_{np}")), np, input, &[]);
    assert!(!run.ok, "case {name}: the run should fail but exited with {:?}", run.code);
    let error_line = run.text.lines().find(|l| l.contains("ERROR")).unwrap_or("");
    assert!(
        error_line.contains(needle),
        "case {name}: the error should name '{needle}', got '{error_line}'\n{}",
        run.text
    );
}

/// Swap the granular pair style (which has checks of its own) for one with a short cutoff.
fn zero_pair(s: String) -> String {
    s.replace(
        "pair_style granular\npair_coeff * * hooke 1000 0 tangential linear_nohistory 0 0",
        "pair_style zero 0.2\npair_coeff * *",
    )
}

fn fix_case(name: &str, fix: &str, needle: &str) {
    expect_error(name, 0, &input_with(fix, &|s| s), needle);
}

fn script_case(name: &str, edit: &dyn Fn(String) -> String, needle: &str) {
    expect_error(name, 0, &input_with(FIX, edit), needle);
}

#[test]
fn keyword_syntax_errors() {
    fix_case("unknown", &format!("{FIX} foo 1"), "Unknown fix lb/spinner keyword: foo");
    fix_case(
        "missing_value",
        "fix hydro all lb/spinner density 1 viscosity 1 model drag 1 1 dx",
        "keyword dx needs 1 value",
    );
    fix_case(
        "torque_values",
        "fix hydro all lb/spinner dx 0.25 density 1 viscosity 1 model drag 1 1 torque 0 1",
        "keyword torque needs 3 values",
    );
    fix_case(
        "drag_values",
        "fix hydro all lb/spinner dx 0.25 density 1 viscosity 1 model drag 1",
        "keyword model needs 3 values",
    );
    fix_case("not_a_number", "fix hydro all lb/spinner dx abc density 1 viscosity 1 model drag 1 1", "abc");
    fix_case("no_dx", "fix hydro all lb/spinner density 1 viscosity 1 model drag 1 1", "requires keyword dx");
    fix_case("no_density", "fix hydro all lb/spinner dx 0.25 viscosity 1 model drag 1 1", "requires keyword density");
    fix_case("no_viscosity", "fix hydro all lb/spinner dx 0.25 density 1 model drag 1 1", "requires keyword viscosity");
}

#[test]
fn keyword_value_errors() {
    fix_case("dx", &FIX.replace("dx 0.25", "dx -0.25"), "dx must be a positive number");
    fix_case("density", &FIX.replace("density 1.0", "density 0"), "density must be a positive number");
    fix_case("viscosity", &FIX.replace("viscosity 1.0", "viscosity -1"), "viscosity must be a positive number");
    fix_case("nevery", &FIX.replace("nevery 2", "nevery 0"), "nevery must be an integer from 1 to 2147483647, got 0");
    fix_case("model", &FIX.replace("model drag 1 0.1", "model foo"), "model must be lb or drag");
    fix_case("gamma", &FIX.replace("drag 1 0.1", "drag -1 0.1"), "model drag gamma");
    fix_case(
        "solid",
        "fix hydro all lb/spinner dx 0.25 density 1 viscosity 1 solid foo",
        "solid must be superposition or nebb",
    );
    fix_case(
        "weighting",
        "fix hydro all lb/spinner dx 0.25 density 1 viscosity 1 weighting foo",
        "weighting must be nt or eps",
    );
    fix_case("solid_with_drag", &format!("{FIX} solid nebb"), "solid applies to model lb only");
    fix_case("lub_order", &format!("{FIX} lubrication 0.1 0.01"), "lubrication inner cutoff");
    fix_case("tau", &FIX.replace("viscosity 1.0", "viscosity 1e-30"), "tau");
}

#[test]
fn output_and_lubrication_keywords() {
    fix_case("lub_values", &format!("{FIX} lubrication 0.001"), "keyword lubrication needs 2 values");
    fix_case(
        "lub_negative",
        &format!("{FIX} lubrication -0.001 0.25"),
        "lubrication inner cutoff must be a positive number",
    );
    fix_case("output_drag", &format!("{FIX} output 10 fluid 0.5"), "output applies to model lb only");
    fix_case("output_values", &format!("{FIX} output 10 fluid"), "keyword output needs 3 values");
    fix_case(
        "output_interval",
        "fix hydro all lb/spinner dx 0.25 density 1 viscosity 1 nevery 4 output 10 fluid 0.5",
        "positive multiple of nevery (4)",
    );
    fix_case(
        "vtk_interval",
        "fix hydro all lb/spinner dx 0.25 density 1 viscosity 1 nevery 4 vtk 0 fluid",
        "vtk interval",
    );
}

#[test]
fn box_and_setup_errors() {
    fix_case("whole_dx", &FIX.replace("dx 0.25", "dx 0.35"), "whole number of dx along x");
    script_case("periodic_x", &|s| s.replace("boundary p p f", "boundary f p f"), "periodic box along x");
    script_case("periodic_y", &|s| s.replace("boundary p p f", "boundary p f f"), "periodic box along y");
    script_case("periodic_z", &|s| s.replace("boundary p p f", "boundary p p p"), "non-periodic along z");
    script_case(
        "ghost_velocity",
        &|s| zero_pair(s.replace("comm_modify vel yes cutoff 1.5", "comm_modify cutoff 1.5")),
        "comm_modify vel yes",
    );
    script_case(
        "ghost_cutoff",
        &|s| zero_pair(s.replace("comm_modify vel yes cutoff 1.5", "comm_modify vel yes")),
        "comm_modify cutoff",
    );
    script_case(
        "atom_style",
        &|s| {
            s.replace("atom_style sphere", "atom_style atomic")
                .replace("set type 1 diameter 1.0 density 1.0", "mass 1 1.0")
        },
        "requires atom style sphere",
    );
    script_case(
        "triclinic",
        &|s| s.replace("region box block 0 6 0 6 0 3", "region box prism 0 6 0 6 0 3 0.5 0 0"),
        "orthogonal box",
    );
}

#[test]
fn errors_on_two_ranks_do_not_hang() {
    expect_error("unknown", 2, &input_with(&format!("{FIX} foo 1"), &|s| s), "Unknown fix lb/spinner keyword: foo");
    expect_error("whole_dx", 2, &input_with(&FIX.replace("dx 0.25", "dx 0.35"), &|s| s), "whole number of dx along x");
}

/// model lb: spheres the lattice cannot resolve and processor grids it cannot follow.
#[test]
fn lattice_boltzmann_setup_errors() {
    let lb = "fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 nevery 10";
    let small = input_with(lb, &|s| s.replace("set type 1 diameter 1.0", "set type 1 diameter 0.4"));
    expect_error("small_sphere", 0, &small, "at least 2 dx across: diameter 0.4");
    let z_split = input_with(lb, &|s| s.replace("region box block", "processors 1 1 2\nregion box block"));
    expect_error("z_split", 2, &z_split, "cannot split the lattice along z (processor grid 1 1 2)");
    let uneven = input_with(lb, &|s| {
        s.replace("region box block 0 6 0 6 0 3", "processors 2 1 1\nregion box block 0 6.25 0 6 0 3")
    });
    expect_error("uneven_split", 2, &uneven, "processors 1 2 1");
}
