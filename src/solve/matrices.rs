//! Mass, stiffness and viscous damping matrices of the rigid body on its isolators, in the six
//! CG coordinates X = [x y z α β γ] (paper eqs. 3–13, with eq. 11's sign typo corrected).

use crate::model::{Isolator, Model};
use nalgebra::{Matrix3, Matrix3x6, Matrix6, Vector3};

/// skew(a)·v = a × v.
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// Rigid-body transfer from the CG coordinates to the translation of a point on the body:
/// u = B·X with B = [I₃ | skew(P − CG)ᵀ], since θ × a = skew(a)ᵀ θ.
pub fn rigid_transfer(point: &Vector3<f64>, cg: &Vector3<f64>) -> Matrix3x6<f64> {
    let mut b = Matrix3x6::zeros();
    b.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&Matrix3::identity());
    b.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&skew(&(point - cg)).transpose());
    b
}

/// M = diag(m, m, m, J) with J the inertia tensor at the CG (paper eq. 3).
pub fn mass_matrix(model: &Model) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    for i in 0..3 {
        m[(i, i)] = model.body.mass;
    }
    m.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&model.body.inertia.tensor());
    m
}

/// λ·diag(values)·λᵀ: an isolator's p, q, r springs (or dampers) in basic axes (paper eq. 6).
pub fn translational(isolator: &Isolator, values: [f64; 3]) -> Matrix3<f64> {
    let l = &isolator.axes;
    l * Matrix3::from_diagonal(&Vector3::from(values)) * l.transpose()
}

/// Bᵀ·k·B: the 6×6 contribution of a translational element k at a point (paper eqs. 7–10).
fn at_point(k: &Matrix3<f64>, point: &Vector3<f64>, cg: &Vector3<f64>) -> Matrix6<f64> {
    let b = rigid_transfer(point, cg);
    b.transpose() * k * b
}

/// K = Σ Bᵢᵀ kᵢ Bᵢ (paper eq. 12), plus each isolator's rotational springs λ·diag(k_rp, k_rq,
/// k_rr)·λᵀ on the rotations (SPEC §2: a rigid body rotates alike everywhere, so no lever arm).
pub fn stiffness_matrix(model: &Model) -> Matrix6<f64> {
    model
        .isolators
        .iter()
        .map(|i| {
            let mut k = at_point(&translational(i, i.stiffness), &i.position, &model.body.cg);
            let mut rotations = k.fixed_view_mut::<3, 3>(3, 3);
            rotations += translational(i, i.rotational);
            k
        })
        .sum()
}

/// C from the isolators' viscous dampers (paper eq. 13); zero when there are none.
pub fn isolator_damping_matrix(model: &Model) -> Matrix6<f64> {
    model
        .isolators
        .iter()
        .filter_map(|i| {
            i.damping
                .map(|c| at_point(&translational(i, c), &i.position, &model.body.cg))
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skew_is_the_cross_product() {
        let a = Vector3::new(1.0, -2.0, 3.0);
        let v = Vector3::new(0.5, 4.0, -1.0);
        assert_eq!(skew(&a) * v, a.cross(&v));
        assert_eq!(skew(&a).transpose(), -skew(&a));
    }
}
