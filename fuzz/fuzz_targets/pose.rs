//! Pose text (`--pose`, `--to-pose`) in both forms and both quaternion policies: a pose with a
//! proper rotation or a typed error, never a panic.
#![no_main]
use geotraj::pose::QuaternionNorm;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    for rpy in [false, true] {
        for norm in [QuaternionNorm::RequireUnit, QuaternionNorm::Normalize] {
            if let Ok(pose) = geotraj::text::parse_pose(text, rpy, norm) {
                let r = pose.rotation.matrix();
                let orthogonal = (r.transpose() * r - nalgebra::Matrix3::identity())
                    .abs()
                    .max();
                assert!(orthogonal < 1e-9, "{text:?}: R^T R - I = {orthogonal:e}");
                assert!((r.determinant() - 1.0).abs() < 1e-9, "{text:?}");
            }
        }
    }
});
