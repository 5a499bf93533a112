//! Every refusal of the model loader: exit 2, and a message naming the file and the key.

use crate::common;
use common::*;

const INERTIA: &str = "inertia = { xx = 138906.2888, yy = 282884.9983, zz = 343754.0462, xy = 0.0, xz = 0.0, yz = 0.0 }";
const FIRST_AXIAL: &str = "position = [1219.2, 889.0, 254.0]\naxial = [0.0, 0.0, 1.0]";
const FIRST_STIFFNESS: &str = "stiffness = { axial = 4027.92, radial = 4027.92 }";

/// Runs `modes` on the paper's model with `from` replaced by `to` and expects a refusal
/// naming `key` and containing `why`.
fn refused(name: &str, from: &str, to: &str, key: &str, why: &str) {
    let text = vane_text();
    assert!(
        text.contains(from),
        "the fixture no longer contains {from:?}"
    );
    let text = text.replacen(from, to, 1);
    let path = temp_model(name, &text);
    let out = isoverify(&["modes", path.to_str().unwrap()]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{name}: {err}");
    assert!(
        err.contains(path.to_str().unwrap()),
        "{name}: the message names the file: {err}"
    );
    assert!(
        err.contains(key),
        "{name}: the message names {key:?}: {err}"
    );
    assert!(err.contains(why), "{name}: the message says {why:?}: {err}");
    assert!(
        out.stdout.is_empty(),
        "{name}: nothing on stdout when refused"
    );
}

#[test]
fn missing_key() {
    refused(
        "missing",
        "mass = 1.8144\n",
        "",
        "body",
        "missing field `mass`",
    );
}

#[test]
fn misspelled_key() {
    refused(
        "misspelled",
        "modal_ratio = 0.05",
        "modal_ration = 0.05",
        "line 16, column 1 (in [damping])",
        "unknown field `modal_ration`",
    );
}

#[test]
fn unknown_top_level_key() {
    refused(
        "unknown",
        "[units]",
        "solver = \"msc\"\n[units]",
        "line",
        "unknown field `solver`",
    );
}

#[test]
fn non_finite_number() {
    refused("nan", "mass = 1.8144", "mass = nan", "body.mass", "finite");
    refused(
        "inf",
        "cg = [635.0, 406.4, 254.0]",
        "cg = [635.0, inf, 254.0]",
        "body.cg[1]",
        "finite",
    );
}

#[test]
fn mass_not_positive() {
    refused("mass0", "mass = 1.8144", "mass = 0.0", "body.mass", "> 0");
    refused("mass-", "mass = 1.8144", "mass = -1.0", "body.mass", "> 0");
}

#[test]
fn inertia_not_positive_definite() {
    refused(
        "notpd",
        INERTIA,
        "inertia = { xx = 1.0, yy = 1.0, zz = 1.0, xy = 2.0 }",
        "body.inertia",
        "not positive definite",
    );
}

#[test]
fn inertia_breaks_triangle_inequality() {
    refused(
        "triangle",
        INERTIA,
        "inertia = { xx = 1.0, yy = 1.0, zz = 3.0 }",
        "body.inertia",
        "triangle inequality",
    );
}

#[test]
fn zero_length_axis() {
    refused(
        "zeroaxis",
        FIRST_AXIAL,
        "position = [1219.2, 889.0, 254.0]\naxial = [0.0, 0.0, 0.0]",
        "isolator.I.axial",
        "zero-length",
    );
}

#[test]
fn radial_not_perpendicular() {
    refused(
        "perp",
        FIRST_AXIAL,
        &format!("{FIRST_AXIAL}\nradial = [1.0, 0.0, 0.01]"),
        "isolator.I.radial",
        "perpendicular",
    );
}

#[test]
fn radial_needed_for_unequal_radial_stiffness() {
    refused(
        "needq",
        FIRST_STIFFNESS,
        "stiffness = { p = 4027.92, q = 100.0, r = 200.0 }",
        "isolator.I.radial",
        "q axis must be given",
    );
}

#[test]
fn negative_stiffness() {
    refused(
        "negk",
        FIRST_STIFFNESS,
        "stiffness = { axial = 4027.92, radial = -1.0 }",
        "isolator.I.stiffness.q",
        "≥ 0",
    );
}

#[test]
fn no_isolators() {
    let text = vane_text();
    let cut = text.find("[[isolator]]").unwrap();
    let rest = text.find("# Paper Table 8").unwrap();
    let text = format!("{}{}", &text[..cut], &text[rest..]);
    let path = temp_model("noiso", &text);
    let out = isoverify(&["modes", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("isolator: expected at least one"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn duplicate_names() {
    refused(
        "dup",
        "name = \"II\"",
        "name = \"I\"",
        "isolator.name",
        "duplicate isolator name \"I\"",
    );
}

#[test]
fn unknown_units() {
    refused(
        "units",
        "length = \"mm\"",
        "length = \"furlong\"",
        "units.length",
        "\"furlong\"",
    );
    refused(
        "mass-unit",
        "mass = \"Mg\"",
        "mass = \"slug\"",
        "units.mass",
        "\"slug\"",
    );
}

#[test]
fn asd_frequencies_not_increasing() {
    refused(
        "asdorder",
        "points = [[1.0, 0.01], [2000.0, 0.01]]",
        "points = [[1.0, 0.01], [2000.0, 0.01], [1500.0, 0.01]]",
        "excitation.flat-z.asd.points[2]",
        "strictly increase",
    );
}

#[test]
fn asd_level_not_positive() {
    refused(
        "asdlevel",
        "points = [[1.0, 0.01], [2000.0, 0.01]]",
        "points = [[1.0, 0.01], [2000.0, 0.0]]",
        "excitation.flat-z.asd.points[1] level",
        "> 0",
    );
}

#[test]
fn toml_syntax_error_names_the_line() {
    refused("syntax", "mass = 1.8144", "mass = = 1.8144", "line 11", "");
}

/// A mechanism is a warning, not an error: one isolator with only axial stiffness leaves five
/// zero-frequency modes.
#[test]
fn mechanism_is_a_warning() {
    let text = vane_text();
    let cut = text.find("[[isolator]]\nname = \"II\"").unwrap();
    let rest = text.find("# Paper Table 8").unwrap();
    let text = format!("{}{}", &text[..cut], &text[rest..]).replace(
        FIRST_STIFFNESS,
        "stiffness = { axial = 4027.92, radial = 0.0 }",
    );
    let path = temp_model("mechanism", &text);
    let out = isoverify(&["modes", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("warning: the isolators leave 5 zero-frequency mode(s)"),
        "{}",
        stderr(&out)
    );
}

/// The body's inertia from a shape: the paper's box as a rectangular prism, CG at its centroid.
#[test]
fn shape_with_centroid_cg() {
    let text = vane_text()
        .replace("cg = [635.0, 406.4, 254.0]", "cg = \"centroid\"")
        .replace(INERTIA, "shape = { kind = \"rectangular_prism\", dimensions = [1270.0, 812.8, 508.0], origin = [0.0, 0.0, 0.0] }");
    let path = temp_model("shape", &text);
    let model = isoverify::model::Model::load(&path).unwrap();
    assert_eq!(model.body.cg, nalgebra::Vector3::new(635.0, 406.4, 254.0));
    // Vane's printed moments came from rounded inch data: they agree with the closed form to 2e-5.
    assert!(
        rel(model.body.inertia.xx, 138906.2888) < 2e-5,
        "{}",
        model.body.inertia.xx
    );
    assert!(
        rel(model.body.inertia.zz, 343754.0462) < 2e-5,
        "{}",
        model.body.inertia.zz
    );
    refused(
        "badshape",
        INERTIA,
        "shape = { kind = \"dodecahedron\", dimensions = [1.0] }",
        "body.shape.kind",
        "rectangular_prism",
    );
}

#[test]
fn isolators_from_csv() {
    let text = vane_text();
    let cut = text.find("[[isolator]]").unwrap();
    let rest = text.find("# Paper Table 8").unwrap();
    let text = format!(
        "{}isolators = \"mounts.csv\"\n{}",
        &text[..cut],
        &text[rest..]
    );
    // `isolators` is a top-level key, so it must come before the first table.
    let text = text
        .replacen("title =", "isolators = \"mounts.csv\"\ntitle =", 1)
        .replacen("isolators = \"mounts.csv\"\n# Paper", "# Paper", 1);
    let path = temp_model("csv", &text);
    let csv = "name,x,y,z,px,py,pz,kp,kq,kr\n\
               I,1219.2,889.0,254.0,0,0,1,4027.92,4027.92,4027.92\n\
               II,50.8,889.0,254.0,0,0,1,4027.92,4027.92,4027.92\n\
               III,50.8,-76.2,254.0,0,0,1,4027.92,4027.92,4027.92\n\
               IV,1219.2,-76.2,254.0,0,0,1,4027.92,4027.92,4027.92\n";
    std::fs::write(path.with_file_name("mounts.csv"), csv).unwrap();
    let out = isoverify(&["modes", path.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!((v["modes"][5]["frequency_hz"].as_f64().unwrap() - 26.15875).abs() < 5e-6);

    std::fs::write(
        path.with_file_name("mounts.csv"),
        csv.replace("IV,1219.2", "IV,12x9.2"),
    )
    .unwrap();
    let out = isoverify(&["modes", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("mounts.csv") && err.contains("line 5") && err.contains("column x"),
        "{err}"
    );
}

/// Isolators by natural coordinates of the paper's box (a 1270 × 812.8 × 508 mm prism from the
/// origin): the mounts sit 584.2 mm either side of the centroid along x (ξ = ±0.92) and 482.6 mm
/// along y, on brackets beyond the box's faces (η = ±1.1875), in the CG plane (ζ = 0). Same
/// stiffness matrix, so the same frequencies as the fixture's global positions.
#[test]
fn isolators_by_natural_coordinates() {
    let shaped = vane_text().replace(
        INERTIA,
        "shape = { kind = \"rectangular_prism\", dimensions = [1270.0, 812.8, 508.0] }",
    );
    let natural = shaped
        .replace("[1219.2, 889.0, 254.0]", "[0.92, 1.1875, 0.0]")
        .replace("[50.8, 889.0, 254.0]", "[-0.92, 1.1875, 0.0]")
        .replace("[50.8, -76.2, 254.0]", "[-0.92, -1.1875, 0.0]")
        .replace("[1219.2, -76.2, 254.0]", "[0.92, -1.1875, 0.0]")
        .replace("position = [", "natural = [");
    let by_position = isoverify::model::Model::load(&temp_model("global", &shaped)).unwrap();
    let by_natural = isoverify::model::Model::load(&temp_model("natural", &natural)).unwrap();
    for (a, b) in by_position.isolators.iter().zip(&by_natural.isolators) {
        assert!((a.position - b.position).norm() < 1e-9, "{a:?} vs {b:?}");
    }
    refused(
        "natural-without-shape",
        FIRST_AXIAL,
        "natural = [0.92, 1.1875, 0.0]\naxial = [0.0, 0.0, 1.0]",
        "isolator.I.natural",
        "need a solid `body.shape`",
    );
    refused(
        "natural-and-position",
        FIRST_AXIAL,
        "natural = [0.92, 1.1875, 0.0]\nposition = [1219.2, 889.0, 254.0]\naxial = [0.0, 0.0, 1.0]",
        "isolator.I.natural",
        "not both",
    );
    refused(
        "neither",
        FIRST_AXIAL,
        "axial = [0.0, 0.0, 1.0]",
        "isolator.I.position",
        "missing",
    );
}

#[test]
fn grids_that_follow_the_modes_refuse_what_nastran_would() {
    let grid = "[frequencies]\nstart = 10.0\nstop = 2000.0\nstep = 1.0";
    for (name, to, key, why) in [
        (
            "fractions-empty",
            "[frequencies]\nspacing = \"fractions\"\nstop = 2000.0\nfractions = []",
            "frequencies.fractions",
            "at least one fraction",
        ),
        (
            "fractions-negative",
            "[frequencies]\nspacing = \"fractions\"\nstop = 2000.0\nfractions = [1.0, -0.5]",
            "frequencies.fractions[1]",
            "> 0",
        ),
        (
            "between-one-point",
            "[frequencies]\nspacing = \"between-modes\"\nstart = 10.0\nstop = 2000.0\npoints = 1",
            "frequencies.points",
            "expected 2 to 100 000",
        ),
        (
            "between-scale",
            "[frequencies]\nspacing = \"between-modes\"\nstart = 10.0\nstop = 2000.0\nscale = \"cubic\"",
            "frequencies.scale",
            "\"linear\" or \"log\"",
        ),
        (
            "between-log-from-zero",
            "[frequencies]\nspacing = \"between-modes\"\nstart = 0.0\nstop = 2000.0\nscale = \"log\"",
            "frequencies.start",
            "log scale needs start > 0",
        ),
        (
            "fractions-with-step",
            "[frequencies]\nspacing = \"fractions\"\nstop = 2000.0\nfractions = [1.0]\nstep = 1.0",
            "frequencies.step",
            "not used by spacing \"fractions\"",
        ),
    ] {
        refused(name, grid, to, key, why);
    }
}
