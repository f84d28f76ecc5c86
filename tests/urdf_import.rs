//! URDF import: the workarounds for urdf-rs's gaps, the error for every class of bad input
//! (with line and column), and the import report (insta snapshots).

use urdyn::BuildOptions;

fn fixtures() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("fixtures")
}

#[test]
fn messy_but_valid_file_loads_with_a_full_report() {
    let import = urdyn::model_from_file(
        fixtures().join("messy_but_valid.urdf"),
        &BuildOptions::default(),
    )
    .unwrap();
    let m = &import.model;
    assert_eq!(m.nv(), 1);
    // A missing <inertial> and an explicit zero are told apart.
    let no = m.frames()[m.link_frame_id("no_inertial").unwrap()].inertia;
    let zero = m.frames()[m.link_frame_id("explicit_zero").unwrap()].inertia;
    assert!(no.is_none());
    assert_eq!(zero.map(|i| i.mass), Some(0.0));
    // The inertial origin's rotation is applied: R I Rᵀ, with principal moments that differ
    // (so the check fails if the rotation were ignored or applied as Rᵀ I R), checked against
    // the closed form of a rotation about z by θ: I_xx = a c² + b s², I_yy = a s² + b c²,
    // I_xy = (a − b) s c, and about x by φ: I_yy = b c² + c' s², I_yz = (b − c') s c.
    let urdf = r#"<robot name="r"><link name="w"/>
      <link name="yaw"><inertial><origin rpy="0 0 0.5"/><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.01"/></inertial></link>
      <link name="roll"><inertial><origin rpy="0.3 0 0"/><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.01"/></inertial></link>
      <joint name="a" type="continuous"><parent link="w"/><child link="yaw"/></joint>
      <joint name="b" type="continuous"><parent link="w"/><child link="roll"/></joint></robot>"#;
    let r = urdyn::model_from_str(urdf, &BuildOptions::default())
        .unwrap()
        .model;
    let inertia = |name: &str| {
        r.frames()[r.link_frame_id(name).unwrap()]
            .inertia
            .unwrap()
            .inertia_about_com()
    };
    let (a, b, c3) = (0.001, 0.002, 0.01);
    let (s, c) = 0.5f64.sin_cos();
    let yaw = inertia("yaw");
    assert!(
        (yaw[(0, 0)] - (a * c * c + b * s * s)).abs() < 1e-15,
        "{yaw}"
    );
    assert!(
        (yaw[(1, 1)] - (a * s * s + b * c * c)).abs() < 1e-15,
        "{yaw}"
    );
    assert!((yaw[(0, 1)] - (a - b) * s * c).abs() < 1e-15, "{yaw}");
    let (s, c) = 0.3f64.sin_cos();
    let roll = inertia("roll");
    assert!(
        (roll[(1, 1)] - (b * c * c + c3 * s * s)).abs() < 1e-15,
        "{roll}"
    );
    assert!((roll[(1, 2)] - (b - c3) * s * c).abs() < 1e-15, "{roll}");
    insta::assert_snapshot!("messy_report", import.report.to_string());
}

#[test]
fn shipped_robot_reports() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots");
    let mut all = String::new();
    for f in ["planar_2r.urdf", "planar_3r.urdf", "branched.urdf"] {
        all += &urdyn::model_from_file(dir.join(f), &BuildOptions::default())
            .unwrap()
            .report
            .to_string();
    }
    insta::assert_snapshot!("shipped_reports", all);
}

#[test]
fn every_error_class_has_a_clear_message() {
    let mut files: Vec<_> = std::fs::read_dir(fixtures().join("bad"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    let mut out = String::new();
    for f in files {
        let err = urdyn::model_from_file(&f, &BuildOptions::default())
            .expect_err(&format!("{} should fail", f.display()));
        out += &format!("{}: {err}\n", f.file_name().unwrap().to_string_lossy());
    }
    insta::assert_snapshot!("import_errors", out);
}

#[test]
fn urdf_1_2_allows_revolute_without_limit() {
    let text = r#"<robot name="r" version="1.2"><link name="a"/><link name="b"/>
      <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>"#;
    let m = urdyn::model_from_str(text, &BuildOptions::default())
        .unwrap()
        .model;
    assert_eq!(m.nv(), 1);
}

/// A planar joint whose axis is not z moves in the plane normal to its axis: the same robot
/// written with axis z, the joint origin turned by the smallest rotation taking z onto the
/// axis, and the child link's contents expressed in that turned frame, has the same frame
/// poses and mass matrix at every configuration.
#[test]
fn planar_joints_move_in_the_plane_normal_to_any_axis() {
    use urdyn::{Data, algorithms};
    // For axis a = (0, 1, 0): the smallest rotation taking z onto y is −90° about x, so the
    // turned joint frame is origin · Rx(−π/2) (rpy (0.2 − π/2, 0.1, 0)) and the link sits in it at Rx(+π/2): a point
    // (x, y, z) of the link is (x, −z, y) in the turned frame, and the link's inertia
    // ixx iyy izz = (a, b, c) becomes (a, c, b).
    let tilted = r#"<robot name="r">
      <link name="base"/>
      <joint name="p" type="planar"><parent link="base"/><child link="body"/>
        <origin xyz="0.1 0.2 0.3" rpy="0.2 0.1 0"/><axis xyz="0 2 0"/></joint>
      <link name="body"><inertial><origin xyz="0.3 0.1 -0.2"/><mass value="2"/>
        <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.3"/></inertial></link>
      <joint name="r" type="revolute"><parent link="body"/><child link="arm"/>
        <origin xyz="0.5 0.4 0.2"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <link name="arm"><inertial><origin xyz="0 0 0.4"/><mass value="1"/>
        <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.01"/></inertial></link>
    </robot>"#;
    let written_with_z = r#"<robot name="r">
      <link name="base"/>
      <joint name="p" type="planar"><parent link="base"/><child link="turned"/>
        <origin xyz="0.1 0.2 0.3" rpy="-1.3707963267948966 0.1 0"/><axis xyz="0 0 1"/></joint>
      <link name="turned"/>
      <joint name="back" type="fixed"><parent link="turned"/><child link="body"/>
        <origin rpy="1.5707963267948966 0 0"/></joint>
      <link name="body"/>
      <joint name="mass" type="fixed"><parent link="turned"/><child link="body_mass"/>
        <origin xyz="0.3 0.2 0.1"/></joint>
      <link name="body_mass"><inertial><mass value="2"/>
        <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.3" iyz="0" izz="0.2"/></inertial></link>
      <joint name="r" type="revolute"><parent link="turned"/><child link="arm"/>
        <origin xyz="0.5 -0.2 0.4" rpy="1.5707963267948966 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <link name="arm"><inertial><origin xyz="0 0 0.4"/><mass value="1"/>
        <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.01"/></inertial></link>
    </robot>"#;
    let a = urdyn::model_from_str(tilted, &BuildOptions::default())
        .unwrap()
        .model;
    let b = urdyn::model_from_str(written_with_z, &BuildOptions::default())
        .unwrap()
        .model;
    assert_eq!((a.nq(), b.nq()), (4, 4));
    let (mut da, mut db) = (Data::new(&a), Data::new(&b));
    let mut rng = urdyn::SplitMix64(3);
    for _ in 0..20 {
        let q = a.random_configuration(|| rng.next_f64());
        algorithms::forward_kinematics(&a, &mut da, &q).unwrap();
        algorithms::forward_kinematics(&b, &mut db, &q).unwrap();
        // A URDF joint frame is its child link's frame.
        for (name, name_b) in [
            ("body", "body"),
            ("arm", "arm"),
            ("p", "body"),
            ("r", "arm"),
        ] {
            let (fa, fb) = (a.frame_id(name).unwrap(), b.frame_id(name_b).unwrap());
            let (xa, xb) = (da.world_x_frame()[fa], db.world_x_frame()[fb]);
            assert!(
                (xa.rotation - xb.rotation).norm() < 1e-12,
                "{name} at {q:?}"
            );
            assert!(
                (xa.translation - xb.translation).norm() < 1e-12,
                "{name} at {q:?}"
            );
        }
        let ma = algorithms::mass_matrix(&a, &mut da, &q).unwrap().clone();
        let mb = algorithms::mass_matrix(&b, &mut db, &q).unwrap().clone();
        assert!((ma - mb).norm() < 1e-12);
    }
    // The plane is normal to the axis: moving the joint leaves the link's height along the
    // axis (the joint frame's y) unchanged.
    let joint_frame = |q: &[f64], d: &mut Data| {
        algorithms::forward_kinematics(&a, d, q).unwrap();
        (
            d.world_x_frame()[a.frame_id("p").unwrap()],
            d.world_x_frame()[a.frame_id("body").unwrap()],
        )
    };
    let (origin, _) = joint_frame(&[0.0; 4], &mut da);
    let (_, moved) = joint_frame(&[0.7, -0.3, 1.1, 0.0], &mut da);
    let d = origin.rotation.transpose() * (moved.translation - origin.translation);
    assert!(d.y.abs() < 1e-12 && d.x.abs() > 0.1, "{d:?}");
}
