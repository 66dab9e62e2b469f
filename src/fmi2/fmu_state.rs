//! FMU states: a saved instance (fmi2GetFMUstate / fmi2SetFMUstate): the component's run state
//! and inputs beside its shared parameters and equations; and its self-contained byte form
//! (fmi2SerializeFMUstate / fmi2DeSerializeFMUstate): a magic word, a version, the model's GUID,
//! the instance state, the component's numbers and a checksum, so that a state from another
//! model or a damaged buffer is refused with a reason.

use super::calls::State;
use crate::component::{Component, ComponentState};
use crate::error::{Error, Result};

const MAGIC: &[u8; 8] = b"GTFMUST\0";
/// 2: the integrator's history holds its rejected steps.
const VERSION: u32 = 4;

/// A saved instance.
#[derive(Clone)]
pub struct SavedState {
    pub component: ComponentState,
    pub state: State,
    pub stop_time: Option<f64>,
}

fn state_code(s: State) -> u8 {
    match s {
        State::Instantiated => 0,
        State::InitializationMode => 1,
        State::StepComplete => 2,
        State::Error => 3,
        State::Terminated => 4,
    }
}

fn state_from(code: u8) -> Option<State> {
    Some(match code {
        0 => State::Instantiated,
        1 => State::InitializationMode,
        2 => State::StepComplete,
        3 => State::Error,
        4 => State::Terminated,
        _ => return None,
    })
}

fn refused(reason: String) -> Error {
    Error::SavedState { reason }
}

/// FNV-1a, 64 bit.
fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3))
}

pub fn serialize(saved: &SavedState, guid: &str) -> Vec<u8> {
    let numbers = Component::to_numbers(&saved.component);
    let mut out = Vec::with_capacity(64 + guid.len() + 8 * numbers.len());
    out.extend(MAGIC);
    out.extend(VERSION.to_le_bytes());
    out.extend((guid.len() as u32).to_le_bytes());
    out.extend(guid.as_bytes());
    out.push(state_code(saved.state));
    out.extend(saved.stop_time.unwrap_or(f64::NAN).to_le_bytes());
    out.extend((numbers.len() as u64).to_le_bytes());
    for v in numbers {
        out.extend(v.to_le_bytes());
    }
    let sum = checksum(&out);
    out.extend(sum.to_le_bytes());
    out
}

struct Bytes<'a> {
    data: &'a [u8],
    at: usize,
}

impl<'a> Bytes<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8]> {
        let end =
            self.at.checked_add(n).filter(|&e| e <= self.data.len()).ok_or_else(|| refused(format!("the buffer of {} bytes is too short", self.data.len())))?;
        let s = &self.data[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u32(&mut self) -> Result<u32> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }
    fn u64(&mut self) -> Result<u64> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
    fn f64(&mut self) -> Result<f64> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
}

/// Reads a serialized state for a component of this FMU.
pub fn deserialize(bytes: &[u8], guid: &str, component: &Component) -> Result<SavedState> {
    if bytes.len() < MAGIC.len() + 8 || &bytes[..MAGIC.len()] != MAGIC {
        return Err(refused("the buffer is not a serialized state of this FMU (wrong magic word)".into()));
    }
    let (body, tail) = bytes.split_at(bytes.len() - 8);
    if checksum(body) != u64::from_le_bytes(tail.try_into().expect("8 bytes")) {
        return Err(refused("the serialized state is damaged (checksum mismatch)".into()));
    }
    let mut r = Bytes { data: body, at: MAGIC.len() };
    let version = r.u32()?;
    if version != VERSION {
        return Err(refused(format!("the serialized state has version {version}, this FMU reads version {VERSION}")));
    }
    let guid_len = r.u32()? as usize;
    let their_guid = String::from_utf8_lossy(r.take(guid_len)?).into_owned();
    if their_guid != guid {
        return Err(refused(format!("the serialized state belongs to model {their_guid}, not to this model {guid}")));
    }
    let code = r.take(1)?[0];
    let state = state_from(code).ok_or_else(|| refused(format!("the serialized state holds an unknown instance state {code}")))?;
    let stop = r.f64()?;
    let count = r.u64()? as usize;
    if count.checked_mul(8) != Some(body.len() - r.at) {
        return Err(refused(format!("the serialized state announces {count} numbers but holds {} bytes of them", body.len() - r.at)));
    }
    let numbers: Vec<f64> = (0..count).map(|_| r.f64()).collect::<Result<_>>()?;
    let component = component.from_numbers(&numbers)?;
    Ok(SavedState { component, state, stop_time: (!stop.is_nan()).then_some(stop) })
}
