//! Inertia of the ten homogeneous solids of the paper's model definition, aligned with the basic
//! axes. Each gives the centroid (relative to the shape's origin) and the principal moments about
//! the centroid for a given mass, so the inertia is consistent with the body's mass by
//! construction.
//!
//! Origins: the minimum corner for the cube and prism; the centre of the base for the pyramid,
//! cone, cylinders and hemisphere (height along `axis`); the centre for the spheres and the point.

use nalgebra::Vector3;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShapeKind {
    Point,
    Cube,
    RectangularPrism,
    RightRectangularPyramid,
    RightCircularCone,
    RightCircularCylinder,
    HollowRightCircularCylinder,
    Sphere,
    HollowSphere,
    Hemisphere,
}

/// Basic axis index 0, 1, 2 for x, y, z.
pub type Axis = usize;

#[derive(Debug, Clone, PartialEq)]
pub struct Shape {
    pub kind: ShapeKind,
    pub dimensions: Vec<f64>,
    pub origin: Vector3<f64>,
    pub axis: Axis,
}

impl ShapeKind {
    pub const ALL: [(&'static str, ShapeKind, &'static str); 10] = [
        ("point", ShapeKind::Point, "[]"),
        ("cube", ShapeKind::Cube, "[side]"),
        (
            "rectangular_prism",
            ShapeKind::RectangularPrism,
            "[length_x, length_y, length_z]",
        ),
        (
            "right_rectangular_pyramid",
            ShapeKind::RightRectangularPyramid,
            "[base_a, base_b, height] (base_a along the first axis after `axis`, cyclically)",
        ),
        (
            "right_circular_cone",
            ShapeKind::RightCircularCone,
            "[radius, height]",
        ),
        (
            "right_circular_cylinder",
            ShapeKind::RightCircularCylinder,
            "[radius, height]",
        ),
        (
            "hollow_right_circular_cylinder",
            ShapeKind::HollowRightCircularCylinder,
            "[outer_radius, inner_radius, height]",
        ),
        ("sphere", ShapeKind::Sphere, "[radius]"),
        (
            "hollow_sphere",
            ShapeKind::HollowSphere,
            "[outer_radius, inner_radius]",
        ),
        ("hemisphere", ShapeKind::Hemisphere, "[radius]"),
    ];

    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL
            .iter()
            .find(|(n, _, _)| *n == name)
            .map(|(_, k, _)| *k)
    }

    /// What the `dimensions` array holds, for error messages.
    pub fn dimension_help(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, k, _)| *k == self)
            .map(|(_, _, h)| *h)
            .unwrap_or("")
    }

    pub fn dimension_count(self) -> usize {
        match self {
            ShapeKind::Point => 0,
            ShapeKind::Cube | ShapeKind::Sphere | ShapeKind::Hemisphere => 1,
            ShapeKind::RightCircularCone
            | ShapeKind::RightCircularCylinder
            | ShapeKind::HollowSphere => 2,
            ShapeKind::RectangularPrism
            | ShapeKind::RightRectangularPyramid
            | ShapeKind::HollowRightCircularCylinder => 3,
        }
    }
}

impl Shape {
    /// Centroid relative to the origin, in basic axes.
    pub fn centroid_offset(&self) -> Vector3<f64> {
        let d = &self.dimensions;
        let along_axis = |h: f64| {
            let mut v = Vector3::zeros();
            v[self.axis] = h;
            v
        };
        match self.kind {
            ShapeKind::Point | ShapeKind::Sphere | ShapeKind::HollowSphere => Vector3::zeros(),
            ShapeKind::Cube => Vector3::repeat(d[0] / 2.0),
            ShapeKind::RectangularPrism => Vector3::new(d[0], d[1], d[2]) / 2.0,
            ShapeKind::RightRectangularPyramid => along_axis(d[2] / 4.0),
            ShapeKind::RightCircularCone => along_axis(d[1] / 4.0),
            ShapeKind::RightCircularCylinder => along_axis(d[1] / 2.0),
            ShapeKind::HollowRightCircularCylinder => along_axis(d[2] / 2.0),
            ShapeKind::Hemisphere => along_axis(3.0 * d[0] / 8.0),
        }
    }

    /// The axis-aligned box around the solid as (minimum, maximum) corners in basic axes.
    pub fn bounds(&self) -> (Vector3<f64>, Vector3<f64>) {
        let d = &self.dimensions;
        // Transverse half-width w around the origin, 0…h along the axis.
        let axial = |w: f64, h: f64| {
            let (mut lo, mut hi) = (Vector3::repeat(-w), Vector3::repeat(w));
            lo[self.axis] = 0.0;
            hi[self.axis] = h;
            (lo, hi)
        };
        let (lo, hi) = match self.kind {
            ShapeKind::Point => (Vector3::zeros(), Vector3::zeros()),
            ShapeKind::Cube => (Vector3::zeros(), Vector3::repeat(d[0])),
            ShapeKind::RectangularPrism => (Vector3::zeros(), Vector3::new(d[0], d[1], d[2])),
            ShapeKind::RightRectangularPyramid => {
                let (mut lo, mut hi) = axial(0.0, d[2]);
                let (ia, ib) = ((self.axis + 1) % 3, (self.axis + 2) % 3);
                (lo[ia], hi[ia], lo[ib], hi[ib]) =
                    (-d[0] / 2.0, d[0] / 2.0, -d[1] / 2.0, d[1] / 2.0);
                (lo, hi)
            }
            ShapeKind::RightCircularCone | ShapeKind::RightCircularCylinder => axial(d[0], d[1]),
            ShapeKind::HollowRightCircularCylinder => axial(d[0], d[2]),
            ShapeKind::Sphere | ShapeKind::HollowSphere => {
                (Vector3::repeat(-d[0]), Vector3::repeat(d[0]))
            }
            ShapeKind::Hemisphere => axial(d[0], d[0]),
        };
        (self.origin + lo, self.origin + hi)
    }

    /// The point at natural coordinates [ξ, η, ζ]: −1 and +1 are the faces of [`Self::bounds`]
    /// along x, y and z.
    pub fn natural_point(&self, natural: [f64; 3]) -> Vector3<f64> {
        let (lo, hi) = self.bounds();
        (lo + hi) / 2.0 + (hi - lo).component_mul(&Vector3::from(natural)) / 2.0
    }

    /// Principal moments of inertia about the centroid, in basic axes (x, y, z).
    pub fn principal_moments(&self, mass: f64) -> Vector3<f64> {
        let d = &self.dimensions;
        let m = mass;
        // (about the axis, about either transverse axis) for the axisymmetric solids.
        let axisymmetric = |axial: f64, transverse: f64| {
            let mut v = Vector3::repeat(transverse);
            v[self.axis] = axial;
            v
        };
        match self.kind {
            ShapeKind::Point => Vector3::zeros(),
            ShapeKind::Cube => Vector3::repeat(m * d[0] * d[0] / 6.0),
            ShapeKind::RectangularPrism => {
                let (a, b, c) = (d[0], d[1], d[2]);
                Vector3::new(b * b + c * c, a * a + c * c, a * a + b * b) * (m / 12.0)
            }
            ShapeKind::RightRectangularPyramid => {
                // Base a × b, a along the axis after `axis` (cyclically), b along the next.
                let (a, b, h) = (d[0], d[1], d[2]);
                let (ia, ib) = ((self.axis + 1) % 3, (self.axis + 2) % 3);
                let mut v = Vector3::zeros();
                v[self.axis] = m * (a * a + b * b) / 20.0;
                v[ia] = m * (b * b / 20.0 + 3.0 * h * h / 80.0);
                v[ib] = m * (a * a / 20.0 + 3.0 * h * h / 80.0);
                v
            }
            ShapeKind::RightCircularCone => {
                let (r, h) = (d[0], d[1]);
                axisymmetric(
                    0.3 * m * r * r,
                    m * (3.0 * r * r / 20.0 + 3.0 * h * h / 80.0),
                )
            }
            ShapeKind::RightCircularCylinder => {
                let (r, h) = (d[0], d[1]);
                axisymmetric(m * r * r / 2.0, m * (3.0 * r * r + h * h) / 12.0)
            }
            ShapeKind::HollowRightCircularCylinder => {
                let (ro, ri, h) = (d[0], d[1], d[2]);
                let rr = ro * ro + ri * ri;
                axisymmetric(m * rr / 2.0, m * (3.0 * rr + h * h) / 12.0)
            }
            ShapeKind::Sphere => Vector3::repeat(0.4 * m * d[0] * d[0]),
            ShapeKind::HollowSphere => {
                let (ro, ri) = (d[0], d[1]);
                Vector3::repeat(0.4 * m * (ro.powi(5) - ri.powi(5)) / (ro.powi(3) - ri.powi(3)))
            }
            ShapeKind::Hemisphere => {
                let r = d[0];
                axisymmetric(0.4 * m * r * r, 83.0 / 320.0 * m * r * r)
            }
        }
    }

    /// Checks the dimensions, returning what is wrong.
    pub fn check_dimensions(&self) -> Result<(), String> {
        let n = self.kind.dimension_count();
        if self.dimensions.len() != n {
            return Err(format!(
                "expected {n} dimension(s) {}, found {}",
                self.kind.dimension_help(),
                self.dimensions.len()
            ));
        }
        if let Some(bad) = self
            .dimensions
            .iter()
            .find(|v| !(v.is_finite() && **v > 0.0))
        {
            return Err(format!("dimensions must be finite and > 0, found {bad}"));
        }
        let hollow_ok = match self.kind {
            ShapeKind::HollowRightCircularCylinder | ShapeKind::HollowSphere => {
                self.dimensions[1] < self.dimensions[0]
            }
            _ => true,
        };
        if !hollow_ok {
            return Err("inner radius must be smaller than outer radius".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shape(kind: ShapeKind, dimensions: &[f64], axis: Axis) -> Shape {
        Shape {
            kind,
            dimensions: dimensions.to_vec(),
            origin: Vector3::zeros(),
            axis,
        }
    }

    type Inside = Box<dyn Fn(f64, f64, f64) -> bool>;

    /// Numerical integration over a voxel grid: an independent route to every closed form.
    fn voxel_inertia(
        inside: impl Fn(f64, f64, f64) -> bool,
        lo: [f64; 3],
        hi: [f64; 3],
        n: usize,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let h = [
            (hi[0] - lo[0]) / n as f64,
            (hi[1] - lo[1]) / n as f64,
            (hi[2] - lo[2]) / n as f64,
        ];
        let (mut count, mut s1, mut s2) = (0.0, Vector3::zeros(), Vector3::zeros());
        for i in 0..n {
            for j in 0..n {
                for k in 0..n {
                    let p = Vector3::new(
                        lo[0] + (i as f64 + 0.5) * h[0],
                        lo[1] + (j as f64 + 0.5) * h[1],
                        lo[2] + (k as f64 + 0.5) * h[2],
                    );
                    if inside(p.x, p.y, p.z) {
                        count += 1.0;
                        s1 += p;
                        s2 += p.component_mul(&p);
                    }
                }
            }
        }
        let c = s1 / count;
        let var = s2 / count - c.component_mul(&c);
        // Unit mass: I_xx = E[y²] + E[z²] about the centroid.
        (c, Vector3::new(var.y + var.z, var.x + var.z, var.x + var.y))
    }

    fn assert_close(a: Vector3<f64>, b: Vector3<f64>, rel: f64) {
        for i in 0..3 {
            let scale = a.norm().max(1e-12);
            assert!((a[i] - b[i]).abs() <= rel * scale, "{a:?} vs {b:?}");
        }
    }

    #[test]
    fn closed_forms_match_voxel_integration() {
        let n = 120;
        let cases: Vec<(Shape, Inside, [f64; 3], [f64; 3])> = vec![
            (
                shape(ShapeKind::RectangularPrism, &[3.0, 2.0, 1.0], 2),
                Box::new(|_, _, _| true),
                [0.0; 3],
                [3.0, 2.0, 1.0],
            ),
            (
                shape(ShapeKind::RightRectangularPyramid, &[2.0, 1.0, 3.0], 2),
                Box::new(|x: f64, y: f64, z: f64| {
                    let s = 1.0 - z / 3.0;
                    x.abs() <= s * 1.0 && y.abs() <= s * 0.5
                }),
                [-1.0, -0.5, 0.0],
                [1.0, 0.5, 3.0],
            ),
            (
                shape(ShapeKind::RightCircularCone, &[1.0, 2.0], 2),
                Box::new(|x: f64, y: f64, z: f64| (x * x + y * y).sqrt() <= 1.0 - z / 2.0),
                [-1.0, -1.0, 0.0],
                [1.0, 1.0, 2.0],
            ),
            (
                shape(ShapeKind::HollowRightCircularCylinder, &[1.0, 0.5, 2.0], 0),
                Box::new(|_: f64, y: f64, z: f64| {
                    let r2 = y * y + z * z;
                    (0.25..=1.0).contains(&r2)
                }),
                [0.0, -1.0, -1.0],
                [2.0, 1.0, 1.0],
            ),
            (
                shape(ShapeKind::HollowSphere, &[1.0, 0.6], 2),
                Box::new(|x: f64, y: f64, z: f64| (0.36..=1.0).contains(&(x * x + y * y + z * z))),
                [-1.0; 3],
                [1.0; 3],
            ),
            (
                shape(ShapeKind::Hemisphere, &[1.0], 1),
                Box::new(|x: f64, y: f64, z: f64| y >= 0.0 && x * x + y * y + z * z <= 1.0),
                [-1.0, 0.0, -1.0],
                [1.0, 1.0, 1.0],
            ),
        ];
        for (s, inside, lo, hi) in cases {
            let (c, i) = voxel_inertia(inside, lo, hi, n);
            assert_close(s.centroid_offset(), c, 2e-2);
            assert_close(s.principal_moments(1.0), i, 2e-2);
        }
    }

    #[test]
    fn natural_coordinates_span_the_bounding_box() {
        let mut prism = shape(ShapeKind::RectangularPrism, &[1270.0, 812.8, 508.0], 2);
        prism.origin = Vector3::new(10.0, 20.0, 30.0);
        // The paper's isolator I: 584.2 mm from the centroid along x, 482.6 mm along y.
        let p = prism.natural_point([584.2 / 635.0, 482.6 / 406.4, 0.0]);
        assert_close(
            p,
            Vector3::new(10.0 + 1219.2, 20.0 + 889.0, 30.0 + 254.0),
            1e-12,
        );
        // A cone along y: base centred on the origin, apex at +h.
        let cone = shape(ShapeKind::RightCircularCone, &[2.0, 6.0], 1);
        assert_close(
            cone.natural_point([1.0, 1.0, -1.0]),
            Vector3::new(2.0, 6.0, -2.0),
            1e-15,
        );
        assert_close(
            cone.natural_point([0.0, -1.0, 0.0]),
            Vector3::zeros(),
            1e-15,
        );
    }

    #[test]
    fn textbook_values() {
        // Solid sphere 2/5 m r², cylinder about its axis m r²/2, cube m a²/6.
        assert_eq!(
            shape(ShapeKind::Sphere, &[2.0], 2).principal_moments(5.0),
            Vector3::repeat(8.0)
        );
        assert_eq!(
            shape(ShapeKind::RightCircularCylinder, &[2.0, 1.0], 2).principal_moments(3.0)[2],
            6.0
        );
        assert_eq!(
            shape(ShapeKind::Cube, &[3.0], 2).principal_moments(2.0),
            Vector3::repeat(3.0)
        );
        // The paper's box: 1270 × 812.8 × 508 mm, 1.8144 Mg gives Vane's printed moments
        // (Table 3: 138906.2888, 282884.9983, 343754.0462 Mg·mm²).
        let i = shape(ShapeKind::RectangularPrism, &[1270.0, 812.8, 508.0], 2)
            .principal_moments(1.8144);
        assert!((i.x - 138906.2888).abs() < 1e-3 * 138906.0, "{i:?}");
    }
}
