//! The exported FMI 2.0 functions called as a C master calls them: FMU states (get, set,
//! serialize), instances on threads, hostile call sequences, input derivatives and the
//! refusals of bad models and runaway dynamics.

#![cfg(target_arch = "x86_64")]

use geartrain::fmi2::exports::*;
use geartrain::fmi2::host::{Host, Log, Unpacked};
use geartrain::fmi2::types::*;
use geartrain::train::preset;
use std::ffi::{c_char, CString};
use std::sync::atomic::Ordering;

fn unpack(name: &str) -> Unpacked {
    Unpacked::preset(name)
}

/// The instance of the tests: the shared host.
struct Instance<'a> {
    host: Host<'a>,
    c: Fmi2Component,
}

impl<'a> Instance<'a> {
    fn new(fmu: &Unpacked, log: &'a Log) -> Instance<'a> {
        let host = Host::new(fmu, Some(log));
        Instance { c: host.c, host }
    }

    fn init(&self) {
        self.host.init()
    }

    fn step(&self, t: f64, h: f64) -> Fmi2Status {
        self.host.step(t, h)
    }

    fn get(&self, vrs: &[u32]) -> Vec<f64> {
        self.host.get(vrs)
    }

    fn set(&self, vrs: &[u32], values: &[f64]) -> Fmi2Status {
        self.host.set(vrs, values)
    }

    fn last_error(&self) -> String {
        self.host.last_error()
    }
}

/// Every Real output of the model, bit for bit.
fn outputs(fmu: &Unpacked, inst: &Instance) -> Vec<u64> {
    inst.get(&fmu.reals()).into_iter().map(f64::to_bits).collect()
}

fn run(inst: &Instance, from: f64, to: f64, h: f64) {
    inst.host.run(from, to, h)
}

#[test]
fn saved_state_restores_bit_identical_runs() {
    let fmu = unpack("GearPair");
    let log = Log::default();
    let a = Instance::new(&fmu, &log);
    a.init();
    run(&a, 0.0, 0.01, 1e-3);
    let mut state: Fmi2FmuState = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(a.c, &mut state) }, Fmi2Status::Ok);
    run(&a, 0.01, 0.02, 1e-3);
    let first = outputs(&fmu, &a);
    assert_eq!(unsafe { fmi2SetFMUstate(a.c, state) }, Fmi2Status::Ok);
    run(&a, 0.01, 0.02, 1e-3);
    assert!(first == outputs(&fmu, &a), "restored run differs");
    // Serialized into a second instance.
    let mut size = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(a.c, state, &mut size) }, Fmi2Status::Ok);
    let mut bytes = vec![0 as c_char; size];
    assert_eq!(unsafe { fmi2SerializeFMUstate(a.c, state, bytes.as_mut_ptr(), size) }, Fmi2Status::Ok);
    let log_b = Log::default();
    let b = Instance::new(&fmu, &log_b);
    let mut state_b: Fmi2FmuState = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(b.c, bytes.as_ptr(), size, &mut state_b) }, Fmi2Status::Ok, "{}", b.last_error());
    assert_eq!(unsafe { fmi2SetFMUstate(b.c, state_b) }, Fmi2Status::Ok);
    run(&b, 0.01, 0.02, 1e-3);
    assert!(first == outputs(&fmu, &b), "deserialized run differs");
    // A damaged buffer and a state of another model are refused with a reason.
    let mut damaged = bytes.clone();
    damaged[size / 2] ^= 0x10;
    let mut other: Fmi2FmuState = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(b.c, damaged.as_ptr(), size, &mut other) }, Fmi2Status::Error);
    assert!(b.last_error().contains("damaged"), "{}", b.last_error());
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(b.c, bytes.as_ptr(), size / 3, &mut other) }, Fmi2Status::Error);
    let ev = unpack("EvReducer");
    let log_c = Log::default();
    let c = Instance::new(&ev, &log_c);
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(c.c, bytes.as_ptr(), size, &mut other) }, Fmi2Status::Error);
    assert!(c.last_error().contains("belongs to model"), "{}", c.last_error());
    assert!(other.is_null());
    unsafe {
        fmi2FreeFMUstate(a.c, &mut state);
        fmi2FreeFMUstate(b.c, &mut state_b);
    }
    assert!(state.is_null());
}

fn threaded_run(fmu: &Unpacked, torque: f64) -> Vec<u64> {
    let log = Log::default();
    let inst = Instance::new(fmu, &log);
    assert_eq!(inst.set(&[fmu.vr["output.torque"]], &[torque]), Fmi2Status::Ok);
    inst.init();
    run(&inst, 0.0, 0.02, 1e-3);
    outputs(fmu, &inst)
}

#[test]
fn instances_on_two_threads_match_sequential_runs() {
    let fmu = unpack("GearPair");
    let sequential = [threaded_run(&fmu, -300.0), threaded_run(&fmu, -400.0)];
    let parallel = std::thread::scope(|s| {
        let a = s.spawn(|| threaded_run(&fmu, -300.0));
        let b = s.spawn(|| threaded_run(&fmu, -400.0));
        [a.join().unwrap(), b.join().unwrap()]
    });
    assert!(sequential == parallel);
    assert!(sequential[0] != sequential[1]);
}

#[test]
fn reset_gives_the_fresh_instance_back() {
    let fmu = unpack("GearPair");
    let log = Log::default();
    let inst = Instance::new(&fmu, &log);
    inst.init();
    run(&inst, 0.0, 0.01, 1e-3);
    let fresh = outputs(&fmu, &inst);
    assert_eq!(inst.set(&[fmu.vr["output.torque"]], &[-100.0]), Fmi2Status::Ok);
    run(&inst, 0.01, 0.02, 1e-3);
    assert_eq!(unsafe { fmi2Reset(inst.c) }, Fmi2Status::Ok);
    inst.init();
    run(&inst, 0.0, 0.01, 1e-3);
    assert!(fresh == outputs(&fmu, &inst));
}

#[test]
fn input_derivatives_ramp_the_prescribed_speed() {
    let fmu = unpack("GearPair");
    let log = Log::default();
    let inst = Instance::new(&fmu, &log);
    inst.init();
    let (speed, angle) = (fmu.vr["input.speed"], fmu.vr["input.angle"]);
    let w0 = inst.get(&[speed])[0];
    let a = 500.0;
    let order = [1];
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(inst.c, &speed, 1, order.as_ptr(), &a) }, Fmi2Status::Ok);
    let h = 0.01;
    assert_eq!(inst.step(0.0, h), Fmi2Status::Ok);
    let [w1, theta1] = inst.get(&[speed, angle])[..] else { unreachable!() };
    assert!((w1 - (w0 + a * h)).abs() < 1e-9 * w1);
    assert!((theta1 - (w0 * h + 0.5 * a * h * h)).abs() < 1e-12 * theta1, "{theta1}");
    // Second order is refused.
    let order2 = [2];
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(inst.c, &speed, 1, order2.as_ptr(), &a) }, Fmi2Status::Error);
    assert!(inst.last_error().contains("first order"));
}

#[test]
fn bad_models_are_refused_at_exit_initialization_with_the_variable_named() {
    let fmu = unpack("GearPair");
    // Contact ratio below 1 from a tip-shortened spur pair is found when the model is built.
    let log = Log::default();
    let inst = Instance::new(&fmu, &log);
    assert_eq!(unsafe { fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2EnterInitializationMode(inst.c) }, Fmi2Status::Ok);
    for (name, value) in [("pinion.helix_angle", 0.0), ("wheel.helix_angle", 0.0), ("pinion.addendum_coefficient", 0.3), ("wheel.addendum_coefficient", 0.3)] {
        assert_eq!(inst.set(&[fmu.vr[name]], &[value]), Fmi2Status::Ok);
    }
    assert_eq!(unsafe { fmi2ExitInitializationMode(inst.c) }, Fmi2Status::Error);
    assert!(inst.last_error().contains("contact ratio") && inst.last_error().contains("mesh 'mesh'"), "{}", inst.last_error());
    // The error leaves the instance in the error state (FMI 2.0.4 sec. 2.1.3), where it is
    // terminated and freed, or reset.
    assert_eq!(inst.set(&[fmu.vr["wheel.mass"]], &[1.0]), Fmi2Status::Error);
    assert!(inst.last_error().contains("not allowed in state Error"), "{}", inst.last_error());
    assert_eq!(unsafe { fmi2Reset(inst.c) }, Fmi2Status::Ok);
    // A non-positive mass is refused when set, with the bound.
    assert_eq!(inst.set(&[fmu.vr["wheel.mass"]], &[0.0]), Fmi2Status::Error);
    assert!(inst.last_error().contains("wheel.mass = 0 refused") && inst.last_error().contains("[1e-6, 1e7]"), "{}", inst.last_error());
    // Inconsistent speed-driven ports (two engines at speeds the gears do not allow).
    let split = unpack("DoubleInputSplit");
    let log = Log::default();
    let inst = Instance::new(&split, &log);
    assert_eq!(inst.set(&[split.vr["left_input.speed"]], &[900.0]), Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2EnterInitializationMode(inst.c) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2ExitInitializationMode(inst.c) }, Fmi2Status::Error);
    assert!(inst.last_error().contains("left_input.speed") && inst.last_error().contains("disagree"), "{}", inst.last_error());
}

#[test]
fn a_parametric_instability_ends_in_an_error_naming_time_and_mesh() {
    // Undamped, with a large stiffness ripple, the mesh excitation at twice a natural frequency
    // drives the linear model without bound ([Rashidi & Krantz 1992]'s discussion of Mathieu-type systems).
    let fmu = unpack("GearPair");
    let log = Log::default();
    let inst = Instance::new(&fmu, &log);
    let set = |name: &str, v: f64| assert_eq!(inst.set(&[fmu.vr[name]], &[v]), Fmi2Status::Ok, "{name}");
    for name in ["mesh.damping_ratio", "pinion_bearing.damping_ratio", "wheel_bearing.damping_ratio", "input.shaft_damping_ratio", "output.shaft_damping_ratio"]
    {
        set(name, 0.0);
    }
    set("mesh.stiffness_cos[1]", 0.6 * 4.19e8);
    assert_eq!(unsafe { fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2EnterInitializationMode(inst.c) }, Fmi2Status::Ok);
    // The highest mode (the mesh mode): mesh frequency = 2 f_n.
    let train = preset("GearPair").unwrap();
    let modes: Vec<u32> = (1..).map(|i| format!("mode[{i}].frequency")).take_while(|n| fmu.vr.contains_key(n)).map(|n| fmu.vr[&n]).collect();
    let f_n = *inst.get(&modes).last().unwrap();
    let speed = 2.0 * f_n / train.gears[0].teeth as f64 * 2.0 * std::f64::consts::PI;
    set("input.speed", speed);
    assert_eq!(unsafe { fmi2ExitInitializationMode(inst.c) }, Fmi2Status::Ok, "{}", inst.last_error());
    let mut status = Fmi2Status::Ok;
    let mut t = 0.0;
    while status == Fmi2Status::Ok && t < 2.0 {
        status = inst.step(t, 1e-3);
        t += 1e-3;
    }
    assert_eq!(status, Fmi2Status::Error, "the run must end in an error");
    // On the way, the growing swing made the tooth force negative: the logger heard it (as a
    // warning, from a step that returned fmi2OK) before the end.
    let warned = log.messages.lock().unwrap().iter().any(|(s, m)| *s == Fmi2Status::Warning && m.contains("changed sign"));
    assert!(warned, "the teeth parted without a warning");
    let e = inst.last_error();
    assert!(e.contains("mesh 'mesh'") && e.contains("grows without bound") && e.contains("t = ") && e.contains("docs/co-simulation.md"), "{e}");
    // Outputs stay finite, and the instance refuses further steps.
    let dte = inst.get(&[fmu.vr["mesh.dte"], fmu.vr["mesh.force"]]);
    assert!(dte.iter().all(|v| v.is_finite()));
    // fmi2LastSuccessfulTime is where the failed step began, and the slave wants to end.
    let (mut last, mut terminated) = (f64::NAN, FMI2_FALSE);
    assert_eq!(unsafe { fmi2GetRealStatus(inst.c, FMI2_LAST_SUCCESSFUL_TIME, &mut last) }, Fmi2Status::Ok);
    assert!((last - (t - 1e-3)).abs() < 1e-9, "fmi2LastSuccessfulTime {last} s, the failed step began at {} s", t - 1e-3);
    assert_eq!(unsafe { fmi2GetBooleanStatus(inst.c, FMI2_TERMINATED, &mut terminated) }, Fmi2Status::Ok);
    assert_eq!(terminated, FMI2_TRUE, "after a failed step the slave wants the simulation to end");
    assert_eq!(inst.step(t, 1e-3), Fmi2Status::Error);
}

#[test]
fn status_queries_log_formats_and_categories_are_as_the_standard_asks() {
    let fmu = unpack("GearPair");
    let log = Log::default();
    let inst = Instance::new(&fmu, &log);
    inst.init();
    assert_eq!(inst.step(0.0, 1e-3), Fmi2Status::Ok);
    // A status the slave cannot give is fmi2Discard (FMI 2.0.4 sec. 4.2.3), and the instance
    // steps on.
    let mut status = Fmi2Status::Ok;
    let (mut real, mut integer, mut boolean, mut string) = (0.0, 0, FMI2_FALSE, std::ptr::null());
    assert_eq!(unsafe { fmi2GetStatus(inst.c, FMI2_DO_STEP_STATUS, &mut status) }, Fmi2Status::Discard);
    assert!(log.last_refusal().contains("never returns fmi2Pending"), "{}", log.last_refusal());
    assert_eq!(unsafe { fmi2GetRealStatus(inst.c, FMI2_DO_STEP_STATUS, &mut real) }, Fmi2Status::Discard);
    assert_eq!(unsafe { fmi2GetIntegerStatus(inst.c, FMI2_PENDING_STATUS, &mut integer) }, Fmi2Status::Discard);
    assert_eq!(unsafe { fmi2GetBooleanStatus(inst.c, FMI2_LAST_SUCCESSFUL_TIME, &mut boolean) }, Fmi2Status::Discard);
    assert_eq!(unsafe { fmi2GetStringStatus(inst.c, FMI2_PENDING_STATUS, &mut string) }, Fmi2Status::Discard);
    assert_eq!(unsafe { fmi2GetRealStatus(inst.c, FMI2_LAST_SUCCESSFUL_TIME, &mut real) }, Fmi2Status::Ok);
    assert!((real - 1e-3).abs() < 1e-12, "fmi2LastSuccessfulTime {real}");
    assert_eq!(unsafe { fmi2GetBooleanStatus(inst.c, FMI2_TERMINATED, &mut boolean) }, Fmi2Status::Ok);
    assert_eq!(boolean, FMI2_FALSE);
    assert_eq!(inst.step(1e-3, 1e-3), Fmi2Status::Ok, "{}", inst.last_error());

    // logAll: the lifecycle and the statuses, never a message per Set/Get call.
    let all = CString::new("logAll").unwrap();
    assert_eq!(unsafe { fmi2SetDebugLogging(inst.c, 1, 1, [all.as_ptr()].as_ptr()) }, Fmi2Status::Ok);
    let before = log.count.load(Ordering::SeqCst);
    let (speed, reals) = (fmu.vr["input.speed"], fmu.reals());
    let held = inst.get(&[speed])[0];
    let mut t = 2e-3;
    for _ in 0..200 {
        assert_eq!(inst.set(&[speed], &[held]), Fmi2Status::Ok);
        assert_eq!(inst.get(&reals).len(), reals.len());
        assert_eq!(inst.step(t, 1e-4), Fmi2Status::Ok);
        t += 1e-4;
    }
    assert_eq!(log.count.load(Ordering::SeqCst), before, "logAll logged Set, Get or DoStep calls");
    // ... and it does give the lifecycle.
    assert_eq!(unsafe { fmi2Reset(inst.c) }, Fmi2Status::Ok);
    inst.init();
    assert!(
        log.messages.lock().unwrap()[before..].iter().any(|(s, m)| *s == Fmi2Status::Ok && m.contains("initialization done")),
        "logAll gave no lifecycle event"
    );

    // A status category switched off by name is silent, switched on by name heard again.
    let errors = CString::new("logStatusError").unwrap();
    assert_eq!(unsafe { fmi2SetDebugLogging(inst.c, 0, 1, [errors.as_ptr()].as_ptr()) }, Fmi2Status::Ok);
    let before = log.count.load(Ordering::SeqCst);
    assert_eq!(inst.step(99.0, 1e-3), Fmi2Status::Error);
    assert_eq!(log.count.load(Ordering::SeqCst), before, "logStatusError was switched off");
    let again = || {
        assert_eq!(unsafe { fmi2Reset(inst.c) }, Fmi2Status::Ok);
        inst.init();
    };
    again();
    assert_eq!(unsafe { fmi2SetDebugLogging(inst.c, 1, 1, [errors.as_ptr()].as_ptr()) }, Fmi2Status::Ok);
    assert_eq!(inst.step(99.0, 1e-3), Fmi2Status::Error);
    assert!(log.last_refusal().contains("does not match"), "{}", log.last_refusal());
    // Muted again by name, then every category on (no names): heard.
    assert_eq!(unsafe { fmi2SetDebugLogging(inst.c, 0, 1, [errors.as_ptr()].as_ptr()) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2SetDebugLogging(inst.c, 1, 0, std::ptr::null()) }, Fmi2Status::Ok);
    again();
    let before = log.count.load(Ordering::SeqCst);
    assert_eq!(inst.step(98.0, 1e-3), Fmi2Status::Error);
    assert_eq!(log.count.load(Ordering::SeqCst), before + 1, "every category on must unmute logStatusError");

    // A message with '%' reaches the master whole: its format doubles each '%' and holds no
    // conversion, so a master that formats it and one that prints it both show the text.
    let log = Log::default();
    let stiff = Instance::new(&fmu, &log);
    assert_eq!(stiff.set(&[fmu.vr["pinion_bearing.kx"]], &[1e14]), Fmi2Status::Ok, "{}", stiff.last_error());
    assert_eq!(unsafe { fmi2SetupExperiment(stiff.c, 0, 0.0, 0.0, 0, 0.0) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2EnterInitializationMode(stiff.c) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2ExitInitializationMode(stiff.c) }, Fmi2Status::Error);
    let refusal = log.last_refusal();
    assert!(refusal.contains(" % of its strain energy"), "{refusal}");
    let formats = log.formats.lock().unwrap();
    let format = formats.iter().find(|f| f.contains("strain energy")).expect("the refusal's format");
    assert!(format.contains("%% of its strain energy") && format.replace("%%", "").find('%').is_none(), "{format}");
}

/// xorshift64*: deterministic pseudo-random numbers for the hostile-caller test.
struct Random(u64);

impl Random {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn value(&mut self) -> f64 {
        match self.below(8) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => -1e300,
            3 => 1e300,
            4 => -(self.below(1000) as f64),
            5 => 0.0,
            _ => (self.next() as f64 / u64::MAX as f64) * 1e3,
        }
    }
}

#[test]
fn hostile_call_sequences_never_crash_and_every_refusal_logs() {
    let fmu = unpack("GearPair");
    let nvars = fmu.vr.len() as u64;
    let mut rng = Random(0x9e37_79b9_7f4a_7c15);
    for _sequence in 0..20000 {
        let log = Log::default();
        let inst = Instance::new(&fmu, &log);
        let mut time = 0.0;
        for _ in 0..12 {
            let before = log.count.load(Ordering::SeqCst);
            let vr = [if rng.below(10) == 0 { rng.below(1_000_000) as u32 } else { rng.below(nvars) as u32 }];
            let mut out = [0.0f64];
            let mut iout = [0i32];
            let status = match rng.below(14) {
                0 => unsafe { fmi2SetupExperiment(inst.c, 0, 0.0, rng.value(), rng.below(2) as i32, rng.value()) },
                1 => unsafe { fmi2EnterInitializationMode(inst.c) },
                2 => unsafe { fmi2ExitInitializationMode(inst.c) },
                3 | 4 => {
                    // Hostile step sizes, or ordinary ones (long legal steps only cost time).
                    const HOSTILE: [f64; 6] = [f64::NAN, f64::INFINITY, -1e-3, 0.0, 1e300, 1e6];
                    let h = if rng.below(3) == 0 { HOSTILE[rng.below(6) as usize] } else { 1e-4 * (1 + rng.below(20)) as f64 };
                    let t = if rng.below(4) == 0 { rng.value() } else { time };
                    let s = inst.step(t, h);
                    if s == Fmi2Status::Ok {
                        time = t + h;
                    }
                    s
                }
                5 | 6 => unsafe { fmi2GetReal(inst.c, vr.as_ptr(), 1, out.as_mut_ptr()) },
                7 | 8 => inst.set(&vr, &[rng.value()]),
                9 => unsafe { fmi2GetInteger(inst.c, vr.as_ptr(), 1, iout.as_mut_ptr()) },
                10 => unsafe { fmi2Terminate(inst.c) },
                11 => {
                    time = 0.0;
                    unsafe { fmi2Reset(inst.c) }
                }
                12 => {
                    let order = [rng.below(3) as i32];
                    let v = [rng.value()];
                    unsafe { fmi2SetRealInputDerivatives(inst.c, vr.as_ptr(), 1, order.as_ptr(), v.as_ptr()) }
                }
                _ => {
                    let mut state: Fmi2FmuState = std::ptr::null_mut();
                    let s = unsafe { fmi2GetFMUstate(inst.c, &mut state) };
                    let mut size = 0;
                    unsafe {
                        fmi2SerializedFMUstateSize(inst.c, state, &mut size);
                        fmi2FreeFMUstate(inst.c, &mut state);
                    }
                    s
                }
            };
            match status {
                // A value read is always finite (unread out stays 0.0).
                Fmi2Status::Ok => assert!(out[0].is_finite(), "a read returned {}", out[0]),
                // A refusal, and a warning (about unusual random values), says why in the log.
                Fmi2Status::Error | Fmi2Status::Discard | Fmi2Status::Warning => {
                    assert!(log.count.load(Ordering::SeqCst) > before, "a {status:?} logged nothing");
                }
                other => panic!("unexpected status {other:?}"),
            }
        }
    }
}

#[test]
fn debug_logging_categories_are_honoured_and_null_instances_refused() {
    let fmu = unpack("GearPair");
    let log = Log::default();
    let inst = Instance::new(&fmu, &log);
    // Instantiated with loggingOn = false: no event messages.
    inst.init();
    let events = |log: &Log| log.messages.lock().unwrap().iter().filter(|(s, _)| *s == Fmi2Status::Ok).count();
    assert_eq!(events(&log), 0);
    let category = CString::new("logEvents").unwrap();
    let categories = [category.as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(inst.c, 1, 1, categories.as_ptr()) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2Reset(inst.c) }, Fmi2Status::Ok);
    inst.init();
    assert!(events(&log) > 0, "logEvents switched on must log the initialization");
    let unknown = CString::new("logNothing").unwrap();
    let unknown = [unknown.as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(inst.c, 1, 1, unknown.as_ptr()) }, Fmi2Status::Error);
    assert!(inst.last_error().contains("logNothing"));
    // Errors are logged whatever the setting; a NULL instance is refused without a crash.
    assert_eq!(unsafe { fmi2Reset(inst.c) }, Fmi2Status::Ok);
    inst.init();
    assert_eq!(unsafe { fmi2SetDebugLogging(inst.c, 0, 0, std::ptr::null()) }, Fmi2Status::Ok);
    assert_eq!(inst.step(5.0, 1e-3), Fmi2Status::Error);
    assert!(inst.last_error().contains("does not match"));
    assert_eq!(unsafe { fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 1) }, Fmi2Status::Error);
    unsafe { fmi2FreeInstance(std::ptr::null_mut()) };
    // Status queries.
    let mut last = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(inst.c, 2, &mut last) }, Fmi2Status::Ok);
    let mut terminated = 1;
    assert_eq!(unsafe { fmi2GetBooleanStatus(inst.c, 3, &mut terminated) }, Fmi2Status::Ok);
    assert_eq!(terminated, 1, "after fmi2Error the slave wants the run to end");
    assert_eq!(unsafe { fmi2Reset(inst.c) }, Fmi2Status::Ok);
    inst.init();
    assert_eq!(unsafe { fmi2GetBooleanStatus(inst.c, 3, &mut terminated) }, Fmi2Status::Ok);
    assert_eq!(terminated, 0);
    assert_eq!(unsafe { fmi2CancelStep(inst.c) }, Fmi2Status::Error);
}

#[test]
fn instantiation_refuses_wrong_guid_type_and_resources_with_a_reason() {
    let fmu = unpack("GearPair");
    let name = CString::new("test").unwrap();
    let resources = CString::new(fmu.resources.clone()).unwrap();
    let wrong_guid = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let missing = CString::new("file:///nonexistent/resources").unwrap();
    let not_a_uri = CString::new("C:\\models\\resources").unwrap();
    for (kind, guid, location, expected) in [
        (1, &wrong_guid, &resources, "does not match"),
        (0, &fmu.guid, &resources, "Co-Simulation"),
        (1, &fmu.guid, &missing, "cannot read"),
        (1, &fmu.guid, &not_a_uri, "not a file URI"),
    ] {
        let log = Log::default();
        let cb = Fmi2CallbackFunctions {
            logger: geartrain::fmi2::host::logger(),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &log as *const Log as *mut std::ffi::c_void,
        };
        let c = unsafe { fmi2Instantiate(name.as_ptr(), kind, guid.as_ptr(), location.as_ptr(), &cb, 0, 0) };
        assert!(c.is_null());
        let messages = log.messages.lock().unwrap();
        assert!(messages.iter().any(|(s, m)| *s == Fmi2Status::Error && m.contains(expected)), "{expected}: {messages:?}");
    }
    // A NULL callbacks struct and a NULL resource location are survived.
    let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, fmu.guid.as_ptr(), std::ptr::null(), std::ptr::null(), 0, 0) };
    assert!(c.is_null());
}

#[test]
fn resource_locations_in_every_file_uri_form_are_accepted() {
    for (uri, path) in [
        ("file:///tmp/a%20b/resources", "/tmp/a b/resources"),
        ("file:/tmp/x/resources", "/tmp/x/resources"),
        ("file://localhost/tmp/y/resources", "/tmp/y/resources"),
    ] {
        assert_eq!(resource_folder(uri).unwrap(), std::path::PathBuf::from(path), "{uri}");
    }
    assert!(resource_folder("http://example/resources").is_err());
    // What Windows masters pass: a drive letter after the third slash, or a server (UNC).
    for (uri, path) in [
        ("file:///C:/Users/a%20b/GearPair/resources", "C:/Users/a b/GearPair/resources"),
        ("file:/D:/x/resources", "D:/x/resources"),
        ("file://server/share/x/resources", "//server/share/x/resources"),
    ] {
        assert_eq!(uri_path(uri, true).unwrap(), path, "{uri}");
    }
    assert_eq!(uri_path("file:///C:/x", false).unwrap(), "/C:/x", "a Unix path keeps its slash");
}

#[test]
fn every_parameter_set_to_its_own_start_value_initialises() {
    // A master that writes every start value (as some do) must get the model it would have
    // got without writing any: no parameter may refuse its own start value.
    for name in geartrain::train::PRESET_NAMES {
        let fmu = unpack(name);
        let log = Log::default();
        let inst = Instance::new(&fmu, &log);
        assert_eq!(unsafe { fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) }, Fmi2Status::Ok);
        assert_eq!(unsafe { fmi2EnterInitializationMode(inst.c) }, Fmi2Status::Ok);
        for (vr, v) in fmu.variables.iter().enumerate().filter(|(_, v)| v.causality == geartrain::interface::Causality::Parameter) {
            let vr = [vr as u32];
            let start = v.start.expect("a parameter has a start value");
            let status = match v.value_type {
                geartrain::interface::ValueType::Real => unsafe { fmi2SetReal(inst.c, vr.as_ptr(), 1, &start) },
                geartrain::interface::ValueType::Integer => unsafe { fmi2SetInteger(inst.c, vr.as_ptr(), 1, &(start as i32)) },
            };
            assert_eq!(status, Fmi2Status::Ok, "{name}: {} = {start}: {}", v.name, inst.last_error());
        }
        assert_eq!(unsafe { fmi2ExitInitializationMode(inst.c) }, Fmi2Status::Ok, "{name}: {}", inst.last_error());
        // And the same run, bit for bit, as an instance whose start values nobody wrote.
        let untouched = Instance::new(&fmu, &log);
        untouched.init();
        run(&inst, 0.0, 0.003, 1e-3);
        run(&untouched, 0.0, 0.003, 1e-3);
        assert!(outputs(&fmu, &inst) == outputs(&fmu, &untouched), "{name}: writing the start values changed the run");
    }
}

#[test]
fn a_planet_mesh_takes_its_centre_distance_and_direction_from_the_set() {
    // The set places its planets at one carrier radius: a planet mesh's centre distance is
    // derived, and setting it is refused (it used to be accepted and ignored by the layout).
    let fmu = unpack("AutomaticD4");
    let log = Log::default();
    let inst = Instance::new(&fmu, &log);
    let [sun, ring] = ["P1.sun_planet[1].center_distance", "P1.ring_planet[2].center_distance"].map(|n| fmu.vr[n]);
    assert_eq!(unsafe { fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2EnterInitializationMode(inst.c) }, Fmi2Status::Ok);
    let [a_sun, a_ring] = inst.get(&[sun, ring])[..] else { unreachable!() };
    assert!((a_sun - a_ring).abs() < 1e-12 * a_sun, "one carrier radius: {a_sun} and {a_ring}");
    assert_eq!(inst.set(&[sun], &[1.001 * a_sun]), Fmi2Status::Error);
    assert!(inst.last_error().contains("P1.sun_planet[1].center_distance") && inst.last_error().contains("calculated parameter"), "{}", inst.last_error());
    let again = || {
        assert_eq!(unsafe { fmi2Reset(inst.c) }, Fmi2Status::Ok);
        assert_eq!(unsafe { fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) }, Fmi2Status::Ok);
        assert_eq!(unsafe { fmi2EnterInitializationMode(inst.c) }, Fmi2Status::Ok);
    };
    again();
    // Its direction too: the set spaces its planets evenly (planet 2 of P1's three at 120
    // degrees from planet 1), and the direction is no parameter to set.
    let count = (1..).take_while(|i| fmu.vr.contains_key(&format!("P1.sun_planet[{i}].installation_angle"))).count();
    let [psi_1, psi_2] = ["P1.sun_planet[1].installation_angle", "P1.sun_planet[2].installation_angle"].map(|n| fmu.vr[n]);
    let [psi_1_value, psi_2_value] = inst.get(&[psi_1, psi_2])[..] else { unreachable!() };
    let spacing = (psi_2_value - psi_1_value).rem_euclid(2.0 * std::f64::consts::PI);
    assert!(count >= 2 && (spacing - 2.0 * std::f64::consts::PI / count as f64).abs() < 1e-12, "{count} planets, spacing {spacing}");
    assert_eq!(inst.set(&[psi_2], &[psi_2_value + 0.1]), Fmi2Status::Error);
    assert!(inst.last_error().contains("P1.sun_planet[2].installation_angle") && inst.last_error().contains("calculated parameter"), "{}", inst.last_error());
    again();
    assert_eq!(unsafe { fmi2ExitInitializationMode(inst.c) }, Fmi2Status::Ok);
    assert_eq!(inst.get(&[sun])[0], a_sun);
}

#[test]
fn an_input_derivative_survives_setup_and_parameter_changes() {
    // Set while instantiated, before fmi2SetupExperiment and a parameter change: the first step
    // still ramps the prescribed speed (it used to be dropped when the model was rebuilt).
    let fmu = unpack("GearPair");
    let log = Log::default();
    let inst = Instance::new(&fmu, &log);
    let (speed, angle, damping) = (fmu.vr["input.speed"], fmu.vr["input.angle"], fmu.vr["mesh.damping_ratio"]);
    let a = 500.0;
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(inst.c, &speed, 1, &1, &a) }, Fmi2Status::Ok, "{}", inst.last_error());
    assert_eq!(unsafe { fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2EnterInitializationMode(inst.c) }, Fmi2Status::Ok);
    assert_eq!(inst.set(&[damping], &[0.02]), Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2ExitInitializationMode(inst.c) }, Fmi2Status::Ok);
    let w0 = inst.get(&[speed])[0];
    let h = 0.01;
    assert_eq!(inst.step(0.0, h), Fmi2Status::Ok, "{}", inst.last_error());
    let [w1, theta1] = inst.get(&[speed, angle])[..] else { unreachable!() };
    assert!((w1 - (w0 + a * h)).abs() < 1e-9 * w1, "{w1} against {}", w0 + a * h);
    assert!((theta1 - (w0 * h + 0.5 * a * h * h)).abs() < 1e-12 * theta1, "{theta1}");
    // The ramp was the first step's: the next holds the speed reached.
    assert_eq!(inst.step(h, h), Fmi2Status::Ok);
    assert!((inst.get(&[speed])[0] - w1).abs() < 1e-12 * w1);
}

#[test]
fn a_step_too_long_is_discarded_and_a_shorter_one_follows() {
    let fmu = unpack("GearPair");
    let log = Log::default();
    let inst = Instance::new(&fmu, &log);
    inst.init();
    run(&inst, 0.0, 0.01, 1e-3);
    let before = outputs(&fmu, &inst);
    // 1000 s at 6000 rpm needs far more than the 2e6 internal steps a step may take.
    assert_eq!(inst.step(0.01, 1000.0), Fmi2Status::Discard);
    assert!(inst.last_error().contains("internal steps") && inst.last_error().contains("shorter"), "{}", inst.last_error());
    let (mut last, mut terminated) = (f64::NAN, 1);
    assert_eq!(unsafe { fmi2GetRealStatus(inst.c, FMI2_LAST_SUCCESSFUL_TIME, &mut last) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2GetBooleanStatus(inst.c, FMI2_TERMINATED, &mut terminated) }, Fmi2Status::Ok);
    assert!((last - 0.01).abs() < 1e-15 && terminated == FMI2_FALSE, "the instance stays at 0.01 s and usable: {last}, {terminated}");
    assert!(outputs(&fmu, &inst) == before, "a refused step changes nothing");
    // A shorter step runs, and the run goes on as if nothing had been asked.
    run(&inst, 0.01, 0.02, 1e-3);
    let reference = Instance::new(&fmu, &log);
    reference.init();
    run(&reference, 0.0, 0.01, 1e-3);
    run(&reference, 0.01, 0.02, 1e-3);
    assert!(outputs(&fmu, &inst) == outputs(&fmu, &reference));
    // A master that repeats the refused step unchanged gets fmi2Error instead of a loop; the
    // instance is then in the error state, from which a saved FMU state brings it back.
    let mut saved: Fmi2FmuState = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(inst.c, &mut saved) }, Fmi2Status::Ok);
    assert_eq!(inst.step(0.02, 1000.0), Fmi2Status::Discard);
    assert_eq!(inst.step(0.02, 1000.0), Fmi2Status::Error);
    assert!(inst.last_error().contains("repeated unchanged"), "{}", inst.last_error());
    assert_eq!(inst.step(0.02, 1e-3), Fmi2Status::Error);
    assert!(inst.last_error().contains("not allowed in state Error"), "{}", inst.last_error());
    assert_eq!(unsafe { fmi2SetFMUstate(inst.c, saved) }, Fmi2Status::Ok);
    unsafe { fmi2FreeFMUstate(inst.c, &mut saved) };
    // Refused once more; with an input set in between it is a new request: refused again as
    // too long, not as a repetition.
    assert_eq!(inst.step(0.02, 1000.0), Fmi2Status::Discard);
    let speed = fmu.vr["input.speed"];
    let w = inst.get(&[speed])[0];
    assert_eq!(inst.set(&[speed], &[w]), Fmi2Status::Ok);
    assert_eq!(inst.step(0.02, 1000.0), Fmi2Status::Discard, "{}", inst.last_error());
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(inst.c, [speed].as_ptr(), 1, [1].as_ptr(), [0.0].as_ptr()) }, Fmi2Status::Ok);
    assert_eq!(inst.step(0.02, 1000.0), Fmi2Status::Discard, "{}", inst.last_error());
    assert_eq!(inst.step(0.02, 1e-3), Fmi2Status::Ok);
}

#[test]
fn port_output_derivatives_are_the_rates_of_the_outputs() {
    // What a master extrapolates with: d/dt of each port's angle, speed and torque from the
    // equations of motion, against the change over a short step (the mean of the rates at its
    // two ends: second order in the step).
    use geartrain::interface::{Binding, Causality};
    for name in geartrain::train::PRESET_NAMES {
        let fmu = unpack(name);
        let log = Log::default();
        let inst = Instance::new(&fmu, &log);
        inst.init();
        run(&inst, 0.0, 0.01, 1e-3);
        let ports: Vec<u32> = (0..fmu.variables.len() as u32)
            .filter(|&vr| {
                let v = &fmu.variables[vr as usize];
                v.causality == Causality::Output && matches!(v.binding, Binding::Output(row, _) if row.value.rate.is_some())
            })
            .collect();
        assert!(
            ports.len() >= 2 * fmu.variables.iter().filter(|v| matches!(v.binding, Binding::PortInput(_))).count(),
            "{name}: every port has a reaction and an angle with rates"
        );
        let rates = |inst: &Instance| {
            let mut rate = vec![f64::NAN; ports.len()];
            let orders = vec![1; ports.len()];
            assert_eq!(
                unsafe { fmi2GetRealOutputDerivatives(inst.c, ports.as_ptr(), ports.len(), orders.as_ptr(), rate.as_mut_ptr()) },
                Fmi2Status::Ok,
                "{}",
                inst.last_error()
            );
            rate
        };
        // The inputs ramp over the step, their derivatives set again after it: every torque at
        // 2000 N m/s, the speed at 200 rad/s^2 where one port prescribes it (two must keep their
        // ratio). The rates then hold the ramps too.
        let inputs: Vec<(u32, bool)> = (0..fmu.variables.len())
            .filter(|&vr| matches!(fmu.variables[vr].binding, Binding::PortInput(_)))
            .map(|vr| (vr as u32, fmu.variables[vr].unit == geartrain::units::Unit::NewtonMetre))
            .collect();
        let speeds = inputs.iter().filter(|(_, torque)| !torque).count();
        let ramps: Vec<(u32, f64)> =
            inputs.iter().filter(|&&(_, torque)| torque || speeds == 1).map(|&(vr, torque)| (vr, if torque { 2000.0 } else { 200.0 })).collect();
        let ramp = |inst: &Instance| {
            for &(vr, rate) in &ramps {
                assert_eq!(unsafe { fmi2SetRealInputDerivatives(inst.c, [vr].as_ptr(), 1, [1].as_ptr(), [rate].as_ptr()) }, Fmi2Status::Ok);
            }
        };
        let h = 1e-6;
        ramp(&inst);
        let (y0, d0) = (inst.get(&ports), rates(&inst));
        assert_eq!(inst.step(0.01, h), Fmi2Status::Ok);
        ramp(&inst);
        let (y1, d1) = (inst.get(&ports), rates(&inst));
        for i in 0..ports.len() {
            let (change, mean) = ((y1[i] - y0[i]) / h, 0.5 * (d0[i] + d1[i]));
            let scale = d0[i].abs().max(d1[i].abs()).max(1e-9);
            assert!(
                (change - mean).abs() <= 1e-3 * scale,
                "{name} {}: changed at {change}/s, rates {} and {}",
                fmu.variables[ports[i] as usize].name,
                d0[i],
                d1[i]
            );
        }
        // Other outputs and other orders are refused with the reason.
        let dte = [fmu.vr[&format!("{}.dte", geartrain::model::Model::preset(name).unwrap().meshes.values().next().unwrap().name)]];
        let mut value = [0.0];
        assert_eq!(unsafe { fmi2GetRealOutputDerivatives(inst.c, dte.as_ptr(), 1, [1].as_ptr(), value.as_mut_ptr()) }, Fmi2Status::Error);
        assert!(inst.last_error().contains("no derivative") && inst.last_error().contains("ports"), "{}", inst.last_error());
        assert_eq!(unsafe { fmi2GetRealOutputDerivatives(inst.c, ports.as_ptr(), 1, [2].as_ptr(), value.as_mut_ptr()) }, Fmi2Status::Error);
    }
}

#[test]
fn the_outputs_that_follow_an_input_at_once_are_the_declared_ones() {
    // ModelStructure's dependencies: set an input and read every output before any step. What
    // changes must be exactly what the variable table declares (a master orders its algebraic
    // loops by it); nothing else may move.
    use geartrain::interface::{Binding, Causality};
    for name in geartrain::train::PRESET_NAMES {
        let fmu = unpack(name);
        let log = Log::default();
        let inst = Instance::new(&fmu, &log);
        inst.init();
        let outputs: Vec<u32> = fmu.reals().into_iter().filter(|&vr| fmu.variables[vr as usize].causality == Causality::Output).collect();
        // Right after initialisation (the static start is frozen at fmi2ExitInitializationMode)
        // and after some steps.
        for at in [0.0, 0.005] {
            if at > 0.0 {
                run(&inst, 0.0, at, 1e-3);
            }
            for (vr, v) in fmu.variables.iter().enumerate() {
                let Binding::PortInput(port) = v.binding else { continue };
                let before = inst.get(&outputs);
                let value = inst.get(&[vr as u32])[0];
                assert_eq!(inst.set(&[vr as u32], &[value * 1.001 + 1.0]), Fmi2Status::Ok);
                let after = inst.get(&outputs);
                assert_eq!(inst.set(&[vr as u32], &[value]), Fmi2Status::Ok);
                for (i, &o) in outputs.iter().enumerate() {
                    let declared = fmu.variables[o as usize].direct_input == Some(port);
                    let moved = before[i].to_bits() != after[i].to_bits();
                    assert_eq!(
                        moved, declared,
                        "{name} at t = {at} s: {} after {} changed: {moved}, declared: {declared}",
                        fmu.variables[o as usize].name, v.name
                    );
                }
            }
        }
    }
}

#[test]
fn the_masters_tolerance_governs_the_integrator() {
    // fmi2SetupExperiment's tolerance is the integrator's relative tolerance (within the range
    // of solver.tolerance, with a warning beyond it); without one, the train file's holds. A
    // looser tolerance gives a DTE further from a tight reference.
    let fmu = unpack("GearPair");
    let log = Log::default();
    let (tolerance, dte) = (fmu.vr["solver.tolerance"], fmu.vr["mesh.dte"]);
    let file_tolerance = preset("GearPair").unwrap().solver.tolerance;
    let run_with = |defined: bool, asked: f64| {
        let inst = Instance::new(&fmu, &log);
        let status = unsafe { fmi2SetupExperiment(inst.c, i32::from(defined), asked, 0.0, 0, 0.0) };
        assert_eq!(unsafe { fmi2EnterInitializationMode(inst.c) }, Fmi2Status::Ok);
        assert_eq!(unsafe { fmi2ExitInitializationMode(inst.c) }, Fmi2Status::Ok);
        let taken = inst.get(&[tolerance])[0];
        run(&inst, 0.0, 0.02, 1e-3);
        (status, taken, inst.get(&[dte])[0])
    };
    let (status, taken, _) = run_with(false, 0.0);
    assert!(status == Fmi2Status::Ok && taken == file_tolerance, "{status:?} {taken}");
    let (status, taken, _) = run_with(true, 0.5);
    // Outside the range the tolerance is taken within it: said in the log, the call fmi2OK.
    assert!(status == Fmi2Status::Ok && taken == 1e-2, "{status:?} {taken}");
    let (_, _, reference) = run_with(true, 1e-12);
    let (status, taken, loose) = run_with(true, 1e-3);
    let (_, _, tight) = run_with(true, 1e-8);
    assert!(status == Fmi2Status::Ok && taken == 1e-3);
    assert!((loose - reference).abs() > 10.0 * (tight - reference).abs(), "errors {} (1e-3) and {} (1e-8)", loose - reference, tight - reference);
}

#[test]
fn a_load_that_passes_to_the_other_flanks_is_reported_once_with_a_warning() {
    // GearPair with a tooth force that changes sign: the step that first shows it logs a
    // warning with the mesh, the time and the force (and returns fmi2OK: advice is no status),
    // and later steps do not repeat it.
    let fmu = unpack("GearPair");
    let torque = fmu.vr["output.torque"];
    let warnings = |log: &Log| log.messages.lock().unwrap().iter().filter(|(s, _)| *s == Fmi2Status::Warning).map(|(_, m)| m.clone()).collect::<Vec<_>>();
    let run_at = |start: f64, then: f64| {
        let log = Log::default();
        let inst = Instance::new(&fmu, &log);
        assert_eq!(unsafe { fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) }, Fmi2Status::Ok);
        assert_eq!(unsafe { fmi2EnterInitializationMode(inst.c) }, Fmi2Status::Ok);
        assert_eq!(inst.set(&[torque], &[start]), Fmi2Status::Ok);
        assert_eq!(unsafe { fmi2ExitInitializationMode(inst.c) }, Fmi2Status::Ok, "{}", inst.last_error());
        let statuses: Vec<Fmi2Status> = (0..30)
            .map(|i| {
                if i == 10 {
                    assert_eq!(inst.set(&[torque], &[then]), Fmi2Status::Ok);
                }
                inst.step(i as f64 * 1e-3, 1e-3)
            })
            .collect();
        assert!(statuses.iter().all(|&s| s == Fmi2Status::Ok), "{statuses:?}");
        let messages = warnings(&log);
        (messages.len(), messages)
    };
    // A tenth of a newton metre: the start's transient already swings the force through zero;
    // the warning says so, without co-simulation advice.
    let (count, messages) = run_at(-0.1, -0.1);
    assert_eq!(count, 1, "{messages:?}");
    // The force it quotes for the static start is the static mean force, 0.1 N m over the
    // wheel's base radius and cos(beta_b) (not the wave's force at the start's phase).
    let quoted: f64 =
        messages[0].split("changed sign, from ").nth(1).and_then(|r| r.split(" N at the static start").next()).and_then(|x| x.parse().ok()).expect("a force");
    let log = Log::default();
    let inst = Instance::new(&fmu, &log);
    inst.init();
    let [base_radius, helix] = inst.get(&[fmu.vr["wheel.base_radius"], fmu.vr["mesh.base_helix_angle"]])[..] else { unreachable!() };
    let mean = 0.1 / (base_radius * helix.cos());
    assert!((quoted / mean - 1.0).abs() < 0.01, "quoted {quoted} N at the static start, mean {mean} N");
    assert!(messages[0].contains("mesh 'mesh'") && messages[0].contains("changed sign") && messages[0].contains("start's transient"), "{}", messages[0]);
    assert!(!messages[0].contains("docs/co-simulation.md"), "{}", messages[0]);
    // The load reversed at once at 10 ms: the force changes sign then, and the warning says what
    // may cause it, a coupled model's input exchanged at too long steps among them.
    let (count, messages) = run_at(-424.1, 424.1);
    assert_eq!(count, 1, "{messages:?}");
    assert!(
        messages[0].contains("changed sign") && messages[0].contains("docs/co-simulation.md") && !messages[0].contains("start's transient"),
        "{}",
        messages[0]
    );
    // At the nominal load, and at a steady reversed one (the wheel driving: the back flanks
    // carry it throughout), the force keeps its sign: no warning.
    for load in [-424.1, 424.1] {
        assert_eq!(run_at(load, load).0, 0, "{load} N m");
    }
}

#[test]
fn after_an_error_in_any_state_terminate_and_free_are_taken() {
    // FMI 2.0.4 sec. 2.1.3: after fmi2Error the instance cannot go on; the master terminates
    // and frees it (or resets it, or sets a saved FMU state). Each state, with an error raised
    // there: a call of the wrong state, a bad value, a train that does not start, a step from
    // the wrong time.
    let fmu = unpack("GearPair");
    let mass = fmu.vr["wheel.mass"];
    type Provoke = fn(&Instance, u32);
    let cases: [(&str, Provoke); 5] = [
        ("instantiated", |inst, _| assert_eq!(unsafe { fmi2ExitInitializationMode(inst.c) }, Fmi2Status::Error)),
        ("initialization mode", |inst, mass| {
            unsafe {
                assert_eq!(fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::Ok);
                assert_eq!(fmi2EnterInitializationMode(inst.c), Fmi2Status::Ok);
            }
            assert_eq!(inst.set(&[mass], &[f64::NAN]), Fmi2Status::Error);
        }),
        ("exit initialization", |inst, _| {
            unsafe {
                assert_eq!(fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::Ok);
                assert_eq!(fmi2EnterInitializationMode(inst.c), Fmi2Status::Ok);
            }
            // A parameter set that forms no train: a spur pair shortened below contact ratio 1.
            let fmu = unpack("GearPair");
            for (name, value) in
                [("pinion.helix_angle", 0.0), ("wheel.helix_angle", 0.0), ("pinion.addendum_coefficient", 0.3), ("wheel.addendum_coefficient", 0.3)]
            {
                assert_eq!(inst.set(&[fmu.vr[name]], &[value]), Fmi2Status::Ok);
            }
            assert_eq!(unsafe { fmi2ExitInitializationMode(inst.c) }, Fmi2Status::Error);
        }),
        ("step complete", |inst, _| {
            inst.init();
            assert_eq!(inst.step(1.0, 1e-3), Fmi2Status::Error);
        }),
        ("terminated", |inst, _| {
            inst.init();
            assert_eq!(unsafe { fmi2Terminate(inst.c) }, Fmi2Status::Ok);
            assert_eq!(inst.step(0.0, 1e-3), Fmi2Status::Error);
        }),
    ];
    for (state, provoke) in cases {
        let log = Log::default();
        let inst = Instance::new(&fmu, &log);
        provoke(&inst, mass);
        // Get* still answers; Terminate is taken; Reset gives the instance back, and freeing
        // (when `inst` drops) is taken too.
        assert_eq!(inst.get(&[mass]).len(), 1, "{state}");
        assert_eq!(unsafe { fmi2Terminate(inst.c) }, Fmi2Status::Ok, "{state}: {}", inst.last_error());
        assert_eq!(unsafe { fmi2Reset(inst.c) }, Fmi2Status::Ok, "{state}");
        inst.init();
        run(&inst, 0.0, 2e-3, 1e-3);
    }
}

#[test]
fn every_output_stays_within_its_declared_bounds_on_a_long_run() {
    // GearPair at 6000 rpm for 17 s: the input's angle passes 1e4 rad at 15.9 s (once its
    // declared max). An angle an output reports has no bound in modelDescription.xml; every
    // other output stays within its min and max.
    let fmu = unpack("GearPair");
    let log = Log::default();
    let inst = Instance::new(&fmu, &log);
    inst.init();
    let outputs: Vec<u32> = fmu.reals().into_iter().filter(|&vr| fmu.variables[vr as usize].causality == geartrain::interface::Causality::Output).collect();
    let angle = fmu.vr["input.angle"];
    assert!(!fmu.variables[angle as usize].bound.1.is_finite(), "input.angle declares a max");
    let h = 1e-2;
    for i in 0..1700 {
        assert_eq!(inst.step(i as f64 * h, h), Fmi2Status::Ok, "{}", inst.last_error());
        if i % 100 == 99 {
            for (&vr, value) in outputs.iter().zip(inst.get(&outputs)) {
                let v = &fmu.variables[vr as usize];
                assert!(v.bound.admits(value), "{} = {value} outside its declared [{}, {}] at {} s", v.name, v.bound.0, v.bound.1, (i + 1) as f64 * h);
            }
        }
    }
    assert!(inst.get(&[angle])[0] > 1e4);
}

#[test]
fn each_change_of_the_tooth_force_sign_is_told_and_a_load_reversal_is_no_coupling_fault() {
    // GearPair at 6000 rpm. A load ramped from -424 to +424 N m over 0.5 s (regenerative
    // braking, say) passes through zero: told as the drive reversing, without the coupling's
    // advice. The start's transient, told first, does not use up the telling: an abrupt load
    // step 0.3 s later is told too.
    let fmu = unpack("GearPair");
    let torque = fmu.vr["output.torque"];
    let advice = |log: &Log| log.messages.lock().unwrap().iter().filter(|(s, _)| *s == Fmi2Status::Warning).map(|(_, m)| m.clone()).collect::<Vec<_>>();
    let log = Log::default();
    let inst = Instance::new(&fmu, &log);
    assert_eq!(unsafe { fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2EnterInitializationMode(inst.c) }, Fmi2Status::Ok);
    assert_eq!(inst.set(&[torque], &[-424.1]), Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2ExitInitializationMode(inst.c) }, Fmi2Status::Ok);
    let h = 1e-3;
    for i in 0..700 {
        let t = i as f64 * h;
        let load = if t < 0.1 { -424.1 } else { (-424.1 + 848.2 * (t - 0.1) / 0.5).min(424.1) };
        assert_eq!(inst.set(&[torque], &[load]), Fmi2Status::Ok);
        assert_eq!(inst.step(t, h), Fmi2Status::Ok, "{}", inst.last_error());
    }
    let told = advice(&log);
    let reversal: Vec<&String> = told.iter().filter(|m| m.contains("passed through zero")).collect();
    assert_eq!(reversal.len(), 1, "{told:?}");
    assert!(!reversal[0].contains("docs/co-simulation.md") && !reversal[0].contains("too abruptly"), "{}", reversal[0]);
    // Started under a light load, the start's transient swings the tooth force through zero
    // (told); the load then rises to the nominal one, and its abrupt reversal at 0.3 s is told
    // again, with what may cause it (it once went unreported: the start had used up the one
    // telling of the run).
    let log = Log::default();
    let inst = Instance::new(&fmu, &log);
    assert_eq!(unsafe { fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) }, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2EnterInitializationMode(inst.c) }, Fmi2Status::Ok);
    assert_eq!(inst.set(&[torque], &[-0.1]), Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2ExitInitializationMode(inst.c) }, Fmi2Status::Ok);
    for i in 0..400 {
        if i == 20 {
            assert_eq!(inst.set(&[torque], &[-424.1]), Fmi2Status::Ok);
        }
        if i == 300 {
            assert_eq!(inst.set(&[torque], &[424.1]), Fmi2Status::Ok);
        }
        assert_eq!(inst.step(i as f64 * h, h), Fmi2Status::Ok, "{}", inst.last_error());
    }
    let told = advice(&log);
    assert!(told.iter().any(|m| m.contains("start's transient")), "{told:?}");
    assert!(told.iter().any(|m| m.contains("at t = 0.30") && m.contains("too abruptly")), "{told:?}");
}
