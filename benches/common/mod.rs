//! The benches' model: six isolators, MIL-STD-810G jet along a skewed direction, 15 to 2000 Hz in
//! 0.25 Hz steps (7941 frequencies).
#![allow(dead_code)] // each bench uses part of it

use isoverify::model::Model;
use std::path::Path;

pub fn model(dampers: bool) -> Model {
    model_with(dampers, "")
}

/// The bench model with extra TOML appended (an [uncertainty] section, say).
pub fn model_with(dampers: bool, extra: &str) -> Model {
    let mut text = String::from(
        r#"title = "bench: six isolators"
[units]
length = "mm"
mass = "Mg"
time = "s"
[body]
mass = 0.02
cg = [150.0, 100.0, 80.0]
inertia = { xx = 90.0, yy = 140.0, zz = 180.0, xy = 3.0, xz = -4.0, yz = 2.0 }
[damping]
modal_ratio = 0.05
[[point]]
name = "connector"
position = [300.0, 100.0, 160.0]
[[excitation]]
name = "jet-z"
direction = [0.1, 0.2, 1.0]
asd = { profile = "MIL-STD-810G-jet" }
[frequencies]
start = 15.0
stop = 2000.0
step = 0.25
"#,
    );
    let positions = [
        [0.0, 0.0, 0.0],
        [300.0, 0.0, 10.0],
        [0.0, 200.0, 5.0],
        [300.0, 200.0, 0.0],
        [150.0, 0.0, 20.0],
        [150.0, 200.0, 15.0],
    ];
    for (i, p) in positions.iter().enumerate() {
        let k = 600.0 + 40.0 * i as f64;
        text.push_str(&format!(
            "[[isolator]]\nname = \"I{i}\"\nposition = [{}, {}, {}]\naxial = [0.1, -0.2, 1.0]\nradial = [1.0, 0.0, -0.1]\nstiffness = {{ p = {k}, q = {}, r = {} }}\n",
            p[0],
            p[1],
            p[2],
            0.5 * k,
            0.4 * k
        ));
        if dampers {
            text.push_str(&format!(
                "damping = {{ p = {}, q = {}, r = {} }}\n",
                0.03 * k / 100.0,
                0.02 * k / 100.0,
                0.01 * k / 100.0
            ));
        }
    }
    text.push_str(extra);
    Model::from_toml(&text, Path::new("bench.toml"), String::new()).unwrap()
}
