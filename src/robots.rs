//! The URDFs in the repository's `robots/` directory, compiled into the crate, so an example
//! or a test runs from any working directory: `urdyn::model_from_str(urdyn::robots::PLANAR_3R,
//! &BuildOptions::default())`. `robots/README.md` lists their parameters.

/// The paper's 2R arm with point masses at the link ends (L = (1, 0.8) m, m = (1.5, 1) kg).
pub const PLANAR_2R: &str = include_str!("../robots/planar_2r.urdf");
/// The 2R arm with uniform slender rods.
pub const PLANAR_2R_RODS: &str = include_str!("../robots/planar_2r_rods.urdf");
/// The paper's 3R arm, uniform slender rods (L = (1, 0.8, 0.6) m, m = (2, 1.5, 1) kg).
pub const PLANAR_3R: &str = include_str!("../robots/planar_3r.urdf");
/// The 3R arm with point masses at the link ends.
pub const PLANAR_3R_POINTS: &str = include_str!("../robots/planar_3r_points.urdf");
/// A small spatial tree: every joint type, fixed joints with inertia to merge, a mimic pair.
pub const BRANCHED: &str = include_str!("../robots/branched.urdf");

/// A planar four-bar linkage as an open tree (ground–crank–coupler, ground–rocker); its loop
/// is closed by `robots/four_bar.constraints.json`.
pub const FOUR_BAR: &str = include_str!("../robots/four_bar.urdf");

/// Every shipped robot as `(file name without .urdf, URDF text)`.
pub const ALL: [(&str, &str); 6] = [
    ("planar_2r", PLANAR_2R),
    ("planar_2r_rods", PLANAR_2R_RODS),
    ("planar_3r", PLANAR_3R),
    ("planar_3r_points", PLANAR_3R_POINTS),
    ("branched", BRANCHED),
    ("four_bar", FOUR_BAR),
];

#[cfg(test)]
mod tests {
    /// Each constant is the file of its name, and every file of `robots/` is listed.
    #[test]
    fn constants_are_the_files_of_robots_dir() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/robots");
        let mut files: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .filter(|n| n.ends_with(".urdf"))
            .collect();
        files.sort();
        let mut listed: Vec<String> = super::ALL
            .iter()
            .map(|(n, _)| format!("{n}.urdf"))
            .collect();
        listed.sort();
        assert_eq!(files, listed);
        for (name, text) in super::ALL {
            assert_eq!(
                std::fs::read_to_string(format!("{dir}/{name}.urdf")).unwrap(),
                text
            );
        }
    }
}
