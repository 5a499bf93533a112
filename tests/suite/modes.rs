//! Native normal modes against the paper's figures and, for a case with no symmetry, against an
//! independent route: stiffness from the strain energy of the isolator springs.

use crate::common;
use common::*;
use isoverify::model::Model;
use isoverify::solve::{mass_matrix, solve_modes, stiffness_matrix};
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

fn load(rel: &str) -> Model {
    Model::load(&fixture(rel)).expect("fixture loads")
}

/// MYSTRAN 18.0 on a CBUSH/CONM2/RBE2 deck prints these (SPEC §5), the same as the paper's Table 6.
#[test]
fn vane1958_frequencies_match_mystran_and_the_paper() {
    let modes = solve_modes(&load("vane1958/model.toml")).unwrap();
    let expected = [14.99768, 14.99768, 14.99768, 22.18948, 26.10931, 26.15875];
    for (m, f) in modes.modes.iter().zip(expected) {
        // To the printed digits: half a unit in the fifth decimal.
        assert!(
            (m.frequency_hz - f).abs() < 5e-6,
            "mode {}: {} vs {f}",
            m.number,
            m.frequency_hz
        );
    }
    assert_eq!(modes.modes[0].repeated_with, vec![2, 3]);
    assert!(modes.modes[3].repeated_with.is_empty());
}

/// Paper Table 7: pure vectors, the triple root along x, y, z, then β, γ, α; constituents
/// 1/√m = 0.7424, 1/√Iyy = 0.00188, 1/√Izz = 0.00171, 1/√Ixx = 0.00268.
#[test]
fn vane1958_constituents_match_table_7() {
    let modes = solve_modes(&load("vane1958/model.toml")).unwrap();
    let expected = [
        (0, 0.7424),
        (1, 0.7424),
        (2, 0.7424),
        (4, 0.00188),
        (5, 0.00171),
        (3, 0.00268),
    ];
    for (m, (dof, value)) in modes.modes.iter().zip(expected) {
        for (j, c) in m.shape.iter().enumerate() {
            if j == dof {
                // Four significant figures, as printed.
                assert!(
                    rel(c.abs(), value) < 5e-4 / value.log10().abs().max(1.0) + 3e-3,
                    "mode {} dof {j}: {c}",
                    m.number
                );
                assert!(*c > 0.0, "sign convention: largest component positive");
            } else {
                assert!(
                    c.abs() < 1e-12,
                    "mode {} dof {j} should be 0, is {c}",
                    m.number
                );
            }
        }
    }
    assert!(rel(modes.modes[0].shape[0], 1.0 / 1.8144f64.sqrt()) < 1e-12);
    assert!(rel(modes.modes[3].shape[4], 1.0 / 282884.9983f64.sqrt()) < 1e-12);
}

/// ½ Σ k (u·axis)² with u = x + θ × a written out with the cross product, not with matrices.
fn spring_energy(model: &Model, x: &Vector6<f64>) -> f64 {
    let t = Vector3::new(x[0], x[1], x[2]);
    let theta = Vector3::new(x[3], x[4], x[5]);
    model
        .isolators
        .iter()
        .map(|iso| {
            let u = t + theta.cross(&(iso.position - model.body.cg));
            (0..3)
                .map(|a| 0.5 * iso.stiffness[a] * u.dot(&iso.axes.column(a)).powi(2))
                .sum::<f64>()
        })
        .sum()
}

/// K by polarisation of the strain energy: K_ij = U(e_i + e_j) − U(e_i) − U(e_j).
fn stiffness_from_energy(model: &Model) -> Matrix6<f64> {
    let e = |i: usize| Vector6::ith(i, 1.0);
    Matrix6::from_fn(|i, j| {
        if i == j {
            2.0 * spring_energy(model, &e(i))
        } else {
            spring_energy(model, &(e(i) + e(j)))
                - spring_energy(model, &e(i))
                - spring_energy(model, &e(j))
        }
    })
}

#[test]
fn inclined_stiffness_equals_the_strain_energy_route() {
    let model = load("inclined/model.toml");
    let k = stiffness_matrix(&model);
    let k_energy = stiffness_from_energy(&model);
    let scale = k.amax();
    assert!((k - k_energy).amax() < 1e-12 * scale, "{k}\n{k_energy}");
    // Every coupling term is present in this asymmetric case (relative to its diagonal terms).
    for i in 0..6 {
        for j in 0..6 {
            assert!(
                k[(i, j)].abs() > 1e-4 * (k[(i, i)] * k[(j, j)]).sqrt(),
                "K[{i}][{j}] = {}",
                k[(i, j)]
            );
        }
    }
}

#[test]
fn inclined_modes_solve_the_eigenproblem_from_the_energy_route() {
    let model = load("inclined/model.toml");
    let modes = solve_modes(&model).unwrap();
    let m = mass_matrix(&model);
    let k = stiffness_from_energy(&model);
    let phi = modes.shape_matrix();
    let orth = phi.transpose() * m * phi;
    assert!((orth - Matrix6::identity()).amax() < 1e-12, "φᵀMφ = I");
    for mode in &modes.modes {
        let v = Vector6::from(mode.shape);
        // Rayleigh quotient from the spring energy: ω² = 2U(φ) / φᵀMφ.
        let omega2 = 2.0 * spring_energy(&model, &v);
        assert!(rel(mode.eigenvalue, omega2) < 1e-12);
        let residual = k * v - m * v * mode.eigenvalue;
        assert!(residual.amax() < 1e-9 * (k * v).amax());
    }
    let f: Vec<f64> = modes.frequencies_hz();
    assert!(f.windows(2).all(|w| w[0] < w[1]));
    for dof in 0..6 {
        let total: f64 = modes
            .modes
            .iter()
            .map(|m| m.effective_mass_fraction[dof])
            .sum();
        assert!(
            (total - 1.0).abs() < 1e-12,
            "effective mass in dof {dof} sums to {total}"
        );
    }
    for mode in &modes.modes {
        let total: f64 = mode.kinetic_energy_fraction.iter().sum();
        assert!((total - 1.0).abs() < 1e-12);
    }
}

/// The model's `xy = ∫xy dm` convention: a cloud of point masses with known moments gives the
/// same rotational block of M as Σ mₖ(|r|²I − r rᵀ).
#[test]
fn products_of_inertia_follow_the_integral_convention() {
    let masses = [
        (0.002, [10.0, 4.0, -3.0]),
        (0.003, [-6.0, 8.0, 5.0]),
        (0.0075, [1.0, -2.0, 0.4]),
    ];
    let total: f64 = masses.iter().map(|(m, _)| m).sum();
    let cg: Vector3<f64> = masses
        .iter()
        .map(|(m, r)| Vector3::from(*r) * *m)
        .sum::<Vector3<f64>>()
        / total;
    let mut tensor = Matrix3::zeros();
    let (mut xy, mut xz, mut yz) = (0.0, 0.0, 0.0);
    for (m, r) in masses {
        let d = Vector3::from(r) - cg;
        tensor += (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * m;
        xy += m * d.x * d.y;
        xz += m * d.x * d.z;
        yz += m * d.y * d.z;
    }
    let text = vane_text().replace(
        "inertia = { xx = 138906.2888, yy = 282884.9983, zz = 343754.0462, xy = 0.0, xz = 0.0, yz = 0.0 }",
        &format!(
            "inertia = {{ xx = {:?}, yy = {:?}, zz = {:?}, xy = {xy:?}, xz = {xz:?}, yz = {yz:?} }}",
            tensor[(0, 0)],
            tensor[(1, 1)],
            tensor[(2, 2)]
        ),
    );
    let path = temp_model("products", &text);
    let model = Model::load(&path).unwrap();
    let m = mass_matrix(&model);
    assert!((m.fixed_view::<3, 3>(3, 3) - tensor).amax() < 1e-15 * tensor.amax());
    assert!(xy.abs() > 0.01 && xz.abs() > 0.01 && yz.abs() > 0.01);
}

/// Under 1 g along z the paper's body sinks by m·g / Σkz = 1.8144·9806.65 / (4·4027.92) mm.
#[test]
fn static_deflection_under_one_g() {
    let modes = solve_modes(&load("vane1958/model.toml")).unwrap();
    let d = modes.static_deflection_1g.unwrap();
    assert!(rel(d[2][2], 1.8144 * 9806.65 / (4.0 * 4027.92)) < 1e-12);
}

#[test]
fn modes_json_carries_the_contract_fields() {
    let out = isoverify(&[
        "modes",
        fixture("vane1958/model.toml").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 6);
    assert_eq!(modes[0]["number"], 1);
    assert!((modes[3]["frequency_hz"].as_f64().unwrap() - 22.18948).abs() < 5e-6);
    assert_eq!(modes[0]["shape"].as_array().unwrap().len(), 6);
    assert!((v["mass_matrix"][0][0].as_f64().unwrap() - 1.8144).abs() < 1e-15);
    assert!((v["stiffness_matrix"][2][2].as_f64().unwrap() - 4.0 * 4027.92).abs() < 1e-9);
    // Same input, same bytes.
    let again = isoverify(&[
        "modes",
        fixture("vane1958/model.toml").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(out.stdout, again.stdout);
}

#[test]
fn modes_table_reads_like_the_paper() {
    let out = isoverify(&["modes", fixture("vane1958/model.toml").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let text = stdout(&out);
    assert!(
        text.contains("14.99768") && text.contains("26.15875"),
        "{text}"
    );
    assert!(text.contains("7.423923e-1"), "{text}");
}
