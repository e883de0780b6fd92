//! URDF `<visual>` elements placed on the model's links: against hand-composed
//! placements (a visual two fixed joints below a chain link, one on a link off the
//! chain), with colours inline and by name. Tolerance 1e-12 (sums of decimals).

use nutarm_core::build::urdf::{urdf_visuals, VisualGeometry};
use nutarm_core::build::{from_urdf, UrdfChain};
use nutarm_core::geometry::Shape;
use nutarm_core::Error;

const ARM: &str = r#"<robot name="r">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base"><visual><geometry><box size="0.2 0.2 0.1"/></geometry>
    <material name="grey"/></visual></link>
  <link name="arm"/>
  <link name="flange"/>
  <link name="hand"><visual name="palm"><origin xyz="0 0 0.05"/>
    <geometry><mesh filename="package://r/hand.dae" scale="0.001 0.001 0.001"/></geometry>
    <material name="own"><color rgba="1 0 0 1"/></material></visual></link>
  <link name="lamp"><visual><geometry><sphere radius="0.03"/></geometry></visual></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="f1" type="fixed"><parent link="arm"/><child link="flange"/>
    <origin xyz="0.4 0 0"/></joint>
  <joint name="f2" type="fixed"><parent link="flange"/><child link="hand"/>
    <origin xyz="0.1 0 0.02"/></joint>
  <joint name="side" type="fixed"><parent link="base"/><child link="lamp"/>
    <origin xyz="0 0.3 0"/></joint>
</robot>"#;

#[test]
fn visuals_ride_their_carrying_links_at_composed_origins() {
    let chain = UrdfChain {
        base: None,
        tip: Some("hand".into()),
    };
    let model = from_urdf(ARM, &chain).unwrap();
    let v = urdf_visuals(ARM, &chain, &model).unwrap();
    let names: Vec<&str> = v.iter().map(|x| x.name.as_str()).collect();
    assert_eq!(names, ["base/0", "palm", "lamp/0"]);
    let (base, palm, lamp) = (&v[0], &v[1], &v[2]);
    assert_eq!((base.link, base.rgba), (0, Some([0.5, 0.5, 0.5, 1.0])));
    assert_eq!(
        base.geometry,
        VisualGeometry::Shape(Shape::Box {
            size: [0.2, 0.2, 0.1]
        })
    );
    // The palm: f1 then f2 then its own origin, in the frame of the link `j` moves.
    assert_eq!((palm.link, palm.link_name.as_str()), (1, "arm"));
    assert_eq!(palm.urdf_link, "hand");
    let want = [0.5, 0.0, 0.07];
    for (a, b) in palm.placement.trans.iter().zip(want) {
        assert!((a - b).abs() < 1e-12, "{:?}", palm.placement.trans);
    }
    assert_eq!(palm.rgba, Some([1.0, 0.0, 0.0, 1.0]));
    assert_eq!(
        palm.geometry,
        VisualGeometry::Mesh {
            filename: "package://r/hand.dae".into(),
            scale: [0.001; 3]
        }
    );
    // The lamp hangs off the base, beside the chain.
    assert_eq!((lamp.link, lamp.rgba), (0, None));
    assert!((lamp.placement.trans[1] - 0.3).abs() < 1e-12);
}

#[test]
fn a_colour_out_of_range_names_its_line() {
    let text = ARM.replace("rgba=\"1 0 0 1\"", "rgba=\"2 0 0 1\"");
    let chain = UrdfChain {
        base: None,
        tip: Some("hand".into()),
    };
    let model = from_urdf(&text, &chain).unwrap();
    match urdf_visuals(&text, &chain, &model) {
        Err(Error::Parse { line, message, .. }) => {
            assert_eq!(line, 9);
            assert!(message.contains("each value is in [0, 1]"), "{message}");
        }
        other => panic!("expected a parse error, got {other:?}"),
    }
}
