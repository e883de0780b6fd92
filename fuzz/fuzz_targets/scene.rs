//! The scene reader on arbitrary bytes: it must return a scene or a typed error, never
//! panic, hang or blow up; and every scene it accepts must be queryable: the nut arm's
//! distance to it at home is a number (or +∞ for an empty scene), never NaN.
#![no_main]

use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;
use nutarm_core::build::{nut_arm, nut_arm_geometry, NutArmParams, NutArmRadii};
use nutarm_core::collision::{distance, CollisionOptions};
use nutarm_core::geometry::RobotGeometry;
use nutarm_core::scene::{parse_scene, MeshSource};
use nutarm_core::Model;

/// Every mesh file name reads as one small ASCII STL tetrahedron, so that mesh
/// obstacles reach the mesh parser and the queries; a name ending in ".bad" fails to
/// read, to exercise that error path too.
struct Tetrahedron;

impl MeshSource for Tetrahedron {
    fn bytes(&self, file: &str) -> Result<Vec<u8>, String> {
        if file.ends_with(".bad") {
            return Err(format!("'{file}' cannot be read"));
        }
        Ok(b"solid t
facet normal 0 0 -1 outer loop vertex 0 0 0 vertex 0 1 0 vertex 1 0 0 endloop endfacet
facet normal 0 -1 0 outer loop vertex 0 0 0 vertex 1 0 0 vertex 0 0 1 endloop endfacet
facet normal -1 0 0 outer loop vertex 0 0 0 vertex 0 0 1 vertex 0 1 0 endloop endfacet
facet normal 1 1 1 outer loop vertex 1 0 0 vertex 0 1 0 vertex 0 0 1 endloop endfacet
endsolid t
"
        .to_vec())
    }
}

/// The nut arm and its geometry, built once for the whole run.
fn arm() -> &'static (Model, RobotGeometry) {
    static ARM: OnceLock<(Model, RobotGeometry)> = OnceLock::new();
    ARM.get_or_init(|| {
        let params = NutArmParams::default();
        let model = nut_arm(&params).expect("the default nut arm builds");
        let geometry = nut_arm_geometry(&model, &params, &NutArmRadii::default())
            .expect("the default nut arm has geometry");
        (model, geometry)
    })
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(scene) = parse_scene(text, &Tetrahedron) else {
        return;
    };
    let (model, geometry) = arm();
    let q = vec![0.0; model.dof()];
    let d = distance(model, geometry, &scene, &q, CollisionOptions::default())
        .expect("home is within the limits");
    assert!(!d.is_nan(), "distance to an accepted scene is NaN");
});
