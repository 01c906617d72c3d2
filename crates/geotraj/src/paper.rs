//! The paper's example data (Kawasaki RS06L), as printed, for reproduction and tests.
//!
//! Tables 2 and 3 of the paper; Table 2 is in mm. `docs/paper-errata.md` lists which printed
//! entries are wrong: [`TABLE2_ERRATA`] marks them.

/// Table 3, t = 0: joint values (rad).
pub const TABLE3_START: [f64; 6] = [-1.73173, -0.43816, -1.93838, 0.06514, -0.53183, -0.65825];
/// Table 3, t = 5 s: joint values (rad).
pub const TABLE3_GOAL: [f64; 6] = [-1.33122, -0.38488, -1.89743, 0.05567, -0.52889, -0.55279];
/// The move's duration (s).
pub const DURATION: f64 = 5.0;

/// One end of Table 2 as printed: position `p` (mm) and the rotation columns `n`, `o`, `a`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrintedPose {
    /// Tool position (mm).
    pub p: [f64; 3],
    /// Normal vector (first column of R).
    pub n: [f64; 3],
    /// Orientation vector (second column).
    pub o: [f64; 3],
    /// Approach vector (third column).
    pub a: [f64; 3],
}

/// Table 2, t = 0, as printed.
pub const TABLE2_START: PrintedPose = PrintedPose {
    p: [-194.1970, -1196.2542, -924.989403],
    n: [-8.3173297, 1.122066, -0.209403],
    o: [0.90235, 0.68201, -0.10494],
    a: [-0.00457, -0.23418, -0.97218],
};

/// Table 2, t = 5 s, as printed.
pub const TABLE2_GOAL: PrintedPose = PrintedPose {
    p: [304.7006, -1247.4042, -831.73297],
    n: [-0.664937, 0.969651, -0.29735],
    o: [0.73957, 0.24437, -0.13394],
    a: [0.10437, -0.30897, -0.94532],
};

/// A printed Table 2 entry that docs/paper-errata.md lists as wrong: (end: 0 start / 1 goal,
/// vector name, component 0..3, the reason).
pub const TABLE2_ERRATA: &[(usize, &str, usize, &str)] = &[
    (0, "n", 0, "copy error: the digits of p_z at t = 5 s"),
    (
        0,
        "n",
        1,
        "n_y matches no consistent FK; printed n is not a unit vector",
    ),
    (
        1,
        "n",
        1,
        "n_y matches no consistent FK; printed n is not a unit vector",
    ),
    (
        0,
        "o",
        1,
        "o_y matches no consistent FK; printed o is not a unit vector",
    ),
    (
        1,
        "o",
        1,
        "o_y matches no consistent FK; printed o is not a unit vector",
    ),
];

/// The reason a Table 2 entry is wrong, if docs/paper-errata.md lists it.
pub fn table2_erratum(end: usize, vector: &str, component: usize) -> Option<&'static str> {
    TABLE2_ERRATA
        .iter()
        .find(|(e, v, c, _)| *e == end && *v == vector && *c == component)
        .map(|(_, _, _, why)| *why)
}
