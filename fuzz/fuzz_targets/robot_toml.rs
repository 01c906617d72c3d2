//! The TOML robot description (as `--robot FILE.toml` reads it) on arbitrary text: a robot or
//! a typed error, never a panic.
#![no_main]
use geotraj::robot::description::RobotDescription;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(description) = toml::from_str::<RobotDescription>(text) {
        if let Ok(robot) = description.build() {
            let q = vec![0.0; robot.dof()];
            let _ = geotraj::kinematics::forward_kinematics(&robot, &q);
        }
    }
});
