//! The URDF loader on arbitrary text: a robot or a typed error, never a panic. A chain that
//! loads is also run through forward kinematics at zero.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(robot) = geotraj::robot::urdf::robot_from_urdf(text, None, None) {
        let q = vec![0.0; robot.dof()];
        let _ = geotraj::kinematics::forward_kinematics(&robot, &q);
    }
});
