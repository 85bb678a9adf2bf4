//! FMU states (`fmi2GetFMUstate` & co.) and their byte format (`fmi2SerializeFMUstate` & co.).
//!
//! A [`Snapshot`] is a complete copy of an instance's simulation state: the model (through
//! [`Model::box_clone`]), the values, the clock, the call state and the direct-feedthrough
//! flag. It is handed to the importer as an opaque pointer to a boxed `Snapshot` that starts
//! with a magic number, so a NULL pointer, a pointer that is not a snapshot and a snapshot of
//! another model (other GUID) are refused with a message instead of being used.
//!
//! Byte format, version [`FORMAT_VERSION`], all numbers little-endian:
//!
//! ```text
//! magic            8 bytes  b"PTFMUST\0"
//! version          u32
//! total length     u64      of the whole record, checksum included
//! GUID             u32 length + UTF-8 bytes
//! clock            f64 start, u8 stop defined, f64 stop, f64 time, f64 base, f64 h, u64 n, u64 steps
//! call state       u8       (`State as u8`)
//! dirty            u8
//! values           u32 count, then per value a u8 tag (0 Real, 1 Integer, 2 Boolean, 3 String)
//!                  and f64 | i32 | u8 | u32 length + UTF-8 bytes
//! model            u64 length + the bytes of `Model::serialize`
//! checksum         u64      FNV-1a 64 of every byte before it
//! ```
//!
//! Reading checks, in this order: length, magic, version, declared length (truncation),
//! checksum (corruption), GUID (other model), then every field (types must match the
//! interface), and last the model's own bytes (`Model::deserialize`, given the restored values);
//! any failure is an error message and nothing is changed.

use crate::clock::Clock;
use crate::meta::{ModelInfo, VarType};
use crate::model::{Model, Value, Values};
use crate::state::State;

pub const MAGIC: &[u8; 8] = b"PTFMUST\0";
pub const FORMAT_VERSION: u32 = 1;
/// Magic + version + total length.
const HEADER: usize = 8 + 4 + 8;
const CHECKSUM: usize = 8;
const SNAPSHOT_MAGIC: u64 = u64::from_le_bytes(*b"PTSNAPST");

/// A saved simulation state of one instance (`repr(C)`: the magic number is at offset 0).
#[repr(C)]
pub struct Snapshot {
    magic: u64,
    pub guid: String,
    pub model_name: String,
    pub model: Box<dyn Model>,
    pub values: Values,
    pub clock: Clock,
    pub state: State,
    pub dirty: bool,
}

impl Drop for Snapshot {
    fn drop(&mut self) {
        // A dangling pointer to a freed snapshot then fails the magic check more likely.
        self.magic = 0;
    }
}

impl Snapshot {
    pub fn new(
        info: &ModelInfo,
        model: Box<dyn Model>,
        values: Values,
        clock: Clock,
        state: State,
        dirty: bool,
    ) -> Snapshot {
        Snapshot {
            magic: SNAPSHOT_MAGIC,
            guid: info.guid.clone(),
            model_name: info.model_name.clone(),
            model,
            values,
            clock,
            state,
            dirty,
        }
    }

    /// The snapshot behind an opaque `fmi2FMUstate` pointer.
    ///
    /// # Safety
    /// `ptr` must be NULL or point to readable memory of at least a `Snapshot`'s size (any
    /// pointer returned by this library's `fmi2GetFMUstate`/`fmi2DeSerializeFMUstate` and not
    /// yet freed). Other non-NULL pointers are detected by the magic number on a best-effort
    /// basis only.
    pub unsafe fn from_ptr<'a>(ptr: *mut std::ffi::c_void) -> Result<&'a mut Snapshot, String> {
        if ptr.is_null() {
            return Err("the FMU state is NULL".to_string());
        }
        let ptr = ptr as *mut Snapshot;
        // SAFETY: `ptr` is non-NULL and, by the contract, readable for a `Snapshot`, whose first
        // field is the magic number (`repr(C)`); it is read without forming a reference.
        if unsafe { (*ptr).magic } != SNAPSHOT_MAGIC {
            return Err("the pointer is not an FMU state of this library (or was already freed)".to_string());
        }
        // SAFETY: the magic number matched, so `ptr` is a live snapshot (a foreign pointer whose
        // first 8 bytes match is the best-effort limit stated above); the runtime holds no other
        // reference to it during the importer's call.
        Ok(unsafe { &mut *ptr })
    }

    /// Checks that the snapshot was taken from an instance of the model `info`.
    pub fn check_model(&self, info: &ModelInfo) -> Result<(), String> {
        if self.guid == info.guid {
            Ok(())
        } else {
            Err(format!(
                "the FMU state belongs to model {} (GUID {}), not to this instance of {} (GUID {})",
                self.model_name, self.guid, info.model_name, info.guid
            ))
        }
    }

    /// The snapshot in the byte format described in the module documentation.
    pub fn to_bytes(&self) -> Result<Vec<u8>, String> {
        let mut out = Vec::with_capacity(256);
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&0u64.to_le_bytes()); // total length, patched below
        put_str(&mut out, &self.guid)?;
        let c = &self.clock;
        out.extend_from_slice(&c.start.to_le_bytes());
        out.push(c.stop.is_some() as u8);
        out.extend_from_slice(&c.stop.unwrap_or(0.0).to_le_bytes());
        for x in [c.time, c.base, c.h] {
            out.extend_from_slice(&x.to_le_bytes());
        }
        out.extend_from_slice(&c.n.to_le_bytes());
        out.extend_from_slice(&c.steps.to_le_bytes());
        out.push(self.state as u8);
        out.push(self.dirty as u8);
        put_len32(&mut out, self.values.len())?;
        for vr in 0..self.values.len() as u32 {
            match self.values.slot(vr) {
                Some(Value::Real(x)) => {
                    out.push(0);
                    out.extend_from_slice(&x.to_le_bytes());
                }
                Some(Value::Integer(x)) => {
                    out.push(1);
                    out.extend_from_slice(&x.to_le_bytes());
                }
                Some(Value::Boolean(x)) => {
                    out.push(2);
                    out.push(*x as u8);
                }
                Some(Value::String(s)) => {
                    out.push(3);
                    put_str(&mut out, s)?;
                }
                None => return Err(format!("internal error: value reference {vr} has no value")),
            }
        }
        let mut model = Vec::new();
        self.model.serialize(&mut model).map_err(|e| format!("the model state cannot be serialized: {e}"))?;
        out.extend_from_slice(&(model.len() as u64).to_le_bytes());
        out.extend_from_slice(&model);
        let total = (out.len() + CHECKSUM) as u64;
        out[12..20].copy_from_slice(&total.to_le_bytes());
        let sum = fnv1a(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        Ok(out)
    }

    /// Reads bytes written by [`Snapshot::to_bytes`] for the model `info`; `model` is an
    /// instance of that model into which the model bytes are deserialized.
    pub fn from_bytes(bytes: &[u8], info: &ModelInfo, mut model: Box<dyn Model>) -> Result<Snapshot, String> {
        if bytes.len() < HEADER + CHECKSUM {
            return Err(format!("the serialized FMU state is truncated ({} bytes)", bytes.len()));
        }
        if &bytes[..8] != MAGIC {
            return Err("the bytes are not a serialized FMU state of this library (wrong magic)".to_string());
        }
        let mut r = Reader { bytes, pos: 8 };
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "the serialized FMU state has format version {version}; this library reads version {FORMAT_VERSION}"
            ));
        }
        let total = r.u64()?;
        if total > bytes.len() as u64 {
            return Err(format!("the serialized FMU state is truncated ({} of {total} bytes)", bytes.len()));
        }
        if total != bytes.len() as u64 {
            return Err(format!(
                "the serialized FMU state is {total} bytes long but {} bytes were passed",
                bytes.len()
            ));
        }
        let body = &bytes[..bytes.len() - CHECKSUM];
        let mut sum = [0u8; 8];
        sum.copy_from_slice(&bytes[bytes.len() - CHECKSUM..]);
        if fnv1a(body) != u64::from_le_bytes(sum) {
            return Err("the serialized FMU state is corrupted (checksum mismatch)".to_string());
        }
        let mut r = Reader { bytes: body, pos: HEADER };
        let guid = r.str()?;
        if guid != info.guid {
            return Err(format!(
                "the serialized FMU state belongs to the model with GUID {guid}, not to {} (GUID {})",
                info.model_name, info.guid
            ));
        }
        let start = r.f64()?;
        let stop_defined = r.u8()? != 0;
        let stop = r.f64()?;
        let (time, base, h) = (r.f64()?, r.f64()?, r.f64()?);
        let (n, steps) = (r.u64()?, r.u64()?);
        let clock = Clock { start, stop: stop_defined.then_some(stop), time, base, h, n, steps };
        let code = r.u8()?;
        let state = State::from_code(code).ok_or_else(|| format!("invalid call state {code} in the FMU state"))?;
        let dirty = r.u8()? != 0;

        let count = r.u32()? as usize;
        if count != info.variables.len() {
            return Err(format!(
                "the FMU state holds {count} values but model {} has {} variables",
                info.model_name,
                info.variables.len()
            ));
        }
        let mut values = Values::from_info(info);
        for v in &info.variables {
            let tag = r.u8()?;
            let value = match (tag, v.kind.var_type()) {
                (0, VarType::Real) => Value::Real(r.f64()?),
                (1, VarType::Integer) => Value::Integer(r.i32()?),
                (2, VarType::Boolean) => Value::Boolean(r.u8()? != 0),
                (3, VarType::String) => Value::String(r.str()?.to_string()),
                _ => return Err(format!("the FMU state holds a value of type tag {tag} for variable '{}'", v.name)),
            };
            if let Some(slot) = values.slot_mut(v.value_reference) {
                *slot = value;
            }
        }
        let model_len = r.u64()?;
        let model_bytes = r.take(usize::try_from(model_len).map_err(|_| "model state too large".to_string())?)?;
        if r.pos != body.len() {
            return Err(format!("{} unexpected bytes after the model state", body.len() - r.pos));
        }
        model.deserialize(&values, model_bytes).map_err(|e| format!("the model state cannot be restored: {e}"))?;
        Ok(Snapshot::new(info, model, values, clock, state, dirty))
    }
}

fn put_len32(out: &mut Vec<u8>, len: usize) -> Result<(), String> {
    let len = u32::try_from(len).map_err(|_| format!("length {len} does not fit the FMU state format"))?;
    out.extend_from_slice(&len.to_le_bytes());
    Ok(())
}

fn put_str(out: &mut Vec<u8>, s: &str) -> Result<(), String> {
    put_len32(out, s.len())?;
    out.extend_from_slice(s.as_bytes());
    Ok(())
}

/// FNV-1a, 64 bit: detects truncation and bit flips; not a cryptographic hash.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.pos.checked_add(n).filter(|e| *e <= self.bytes.len());
        match end {
            Some(end) => {
                let s = &self.bytes[self.pos..end];
                self.pos = end;
                Ok(s)
            }
            None => Err(format!("the serialized FMU state ends inside a field at byte {}", self.pos)),
        }
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N)?);
        Ok(a)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.array::<1>()?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.array()?))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    fn str(&mut self) -> Result<&'a str, String> {
        let len = self.u32()? as usize;
        std::str::from_utf8(self.take(len)?).map_err(|_| "a string in the FMU state is not UTF-8".to_string())
    }
}
