//! The one codec for a run's saved state: the algorithm's population, generation and random stream
//! ([`AlgorithmState`]) and a study run's record around it ([`StudyState`]). Every float is stored as
//! its bit pattern, so a resumed run continues bit for bit (and JSON, which cannot hold the infinities
//! of failed designs, never sees one). Files are written atomically: a run killed mid-write leaves
//! the previous checkpoint intact.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::Error;
use crate::nsga2::Individual;
use crate::operators::Rng;
use crate::problem::Evaluation;

/// Bit patterns of `v`.
pub fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Floats from their bit patterns.
pub fn floats(v: &[u64]) -> Vec<f64> {
    v.iter().map(|x| f64::from_bits(*x)).collect()
}

/// A population member.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SavedIndividual {
    x: Vec<u64>,
    objectives: Vec<u64>,
    violation: u64,
    constraints: Vec<u64>,
    failure: Option<String>,
    moments: Vec<u64>,
    rank: usize,
    crowding: u64,
}

impl SavedIndividual {
    /// Save `i`.
    pub fn from(i: &Individual) -> SavedIndividual {
        SavedIndividual {
            x: bits(&i.x),
            objectives: bits(&i.eval.objectives),
            violation: i.eval.violation.to_bits(),
            constraints: bits(&i.eval.constraints),
            failure: i.eval.failure.clone(),
            moments: bits(&i.eval.moments),
            rank: i.rank,
            crowding: i.crowding.to_bits(),
        }
    }

    /// The design variables as saved.
    pub fn design(&self) -> Vec<f64> {
        floats(&self.x)
    }

    /// The member as it was saved.
    pub fn into_individual(self) -> Individual {
        Individual {
            x: floats(&self.x),
            eval: Evaluation {
                objectives: floats(&self.objectives),
                violation: f64::from_bits(self.violation),
                constraints: floats(&self.constraints),
                failure: self.failure,
                moments: floats(&self.moments),
            },
            rank: self.rank,
            crowding: f64::from_bits(self.crowding),
        }
    }
}

/// NSGA-II between generations.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct AlgorithmState {
    /// Generations done.
    pub generation: usize,
    /// The random stream, where the next generation continues it.
    pub rng: Rng,
    /// The ranked population.
    pub population: Vec<SavedIndividual>,
}

/// One evaluated design of a study run: (generation, design, objectives, violation, constraints,
/// failure), floats as bits.
pub type SavedEvaluation = (
    usize,
    Vec<u64>,
    Vec<u64>,
    u64,
    Vec<u64>,
    Option<String>,
    Vec<u64>,
);

/// Everything a resumed study run needs to end exactly where an uninterrupted one would.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StudyState {
    /// Hash of the study text and the settings in force: a checkpoint only resumes its own run.
    pub fingerprint: u64,
    /// The algorithm.
    pub algorithm: AlgorithmState,
    /// Batches evaluated so far (the common-random-number stream counter).
    pub batches: u64,
    /// Hypervolume after each generation.
    pub history: Vec<u64>,
    /// The hypervolume reference point, once fixed.
    pub reference: Option<Vec<u64>>,
    /// Every design evaluated so far, in order.
    pub evaluations: Vec<SavedEvaluation>,
    /// With re-estimated parents, each surviving design's draws so far: (design, per term its
    /// values, failure), floats as bits.
    #[serde(default)]
    pub pool: Vec<SavedDraws>,
}

/// One design's pooled draws, floats as bits.
pub type SavedDraws = (Vec<u64>, Vec<Vec<u64>>, Option<String>);

/// An evaluated design with the generation it was evaluated in.
pub type Evaluated = (usize, Vec<f64>, Evaluation);

/// Save evaluations.
pub fn save_evaluations(evaluations: &[Evaluated]) -> Vec<SavedEvaluation> {
    evaluations
        .iter()
        .map(|(g, x, e)| {
            (
                *g,
                bits(x),
                bits(&e.objectives),
                e.violation.to_bits(),
                bits(&e.constraints),
                e.failure.clone(),
                bits(&e.moments),
            )
        })
        .collect()
}

/// Evaluations as saved.
pub fn load_evaluations(saved: &[SavedEvaluation]) -> Vec<Evaluated> {
    saved
        .iter()
        .map(|(g, x, obj, v, c, f, m)| {
            let eval = Evaluation {
                objectives: floats(obj),
                violation: f64::from_bits(*v),
                constraints: floats(c),
                failure: f.clone(),
                moments: floats(m),
            };
            (*g, floats(x), eval)
        })
        .collect()
}

/// The file around a state: a format tag, the checksum of the state's JSON, and the state. Any
/// changed byte of the state changes its checksum, so a damaged checkpoint is refused, never trusted.
#[derive(Serialize, Deserialize)]
struct Sealed<T> {
    format: String,
    checksum: String,
    state: T,
}

/// The checkpoint format this build writes and reads.
pub const FORMAT: &str = "kingpin-checkpoint-1";

/// The checksum of a state: over its JSON with object keys sorted (`serde_json::Value`'s order), so
/// that anyone who parses the file can recompute it.
fn sum(state: &impl Serialize) -> Result<String, Error> {
    let canonical = serde_json::to_vec(&serde_json::to_value(state)?)?;
    Ok(format!("{:016x}", fmi::guid::checksum(&canonical)))
}

/// Write `state` to `path` atomically ([`write_atomic`]).
pub fn write<T: Serialize>(path: &Path, state: &T) -> Result<(), Error> {
    let sealed = Sealed {
        format: FORMAT.to_string(),
        checksum: sum(state)?,
        state,
    };
    write_atomic(path, &serde_json::to_vec(&sealed)?)
}

/// Write `bytes` to `path` atomically: into `path.tmp` first, renamed over `path` once complete,
/// removed again if anything fails (a full disk, a read-only folder), so that `path` is either the
/// old file or the whole new one and no partial file is left behind. The error names the file and
/// the operating system's cause.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = std::path::PathBuf::from(tmp);
    let written = std::fs::File::create(&tmp).and_then(|mut f| {
        std::io::Write::write_all(&mut f, bytes)?;
        f.sync_all()
    });
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(Error::io(&tmp)(e));
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::io(path)(e)
    })
}

/// Read a state written by [`write()`], refusing a file of another format or whose state does not
/// match its checksum.
pub fn read<T: Serialize + for<'de> Deserialize<'de>>(path: &Path) -> Result<T, Error> {
    let refuse = |why: String| {
        Error::Checkpoint(format!(
            "--resume: {} {why}; nothing was changed",
            path.display()
        ))
    };
    let bytes = fmi::files::read(path, "a checkpoint", crate::study::limits::CHECKPOINT_BYTES)
        .map_err(|e| Error::Checkpoint(format!("--resume: {e}; nothing was changed")))?;
    let sealed: Sealed<T> = serde_json::from_slice(&bytes).map_err(|e| {
        let at = offset(&bytes, e.line(), e.column());
        refuse(format!(
            "is not a kingpin checkpoint: at {}: {e}",
            path_at(&bytes, at)
        ))
    })?;
    if sealed.format != FORMAT {
        return Err(refuse(format!(
            "has format \"{}\"; this kingpin reads \"{FORMAT}\"",
            sealed.format
        )));
    }
    if sum(&sealed.state)? != sealed.checksum {
        return Err(refuse(
            "is damaged: its content does not match its checksum".to_string(),
        ));
    }
    Ok(sealed.state)
}

/// The byte offset of serde_json's 1-based (line, column).
fn offset(json: &[u8], line: usize, column: usize) -> usize {
    let start: usize = json
        .split(|&b| b == b'\n')
        .take(line.saturating_sub(1))
        .map(|l| l.len() + 1)
        .sum();
    (start + column.saturating_sub(1)).min(json.len())
}

/// Where byte `at` of a JSON text sits, as a path of keys and indices (`state.evaluations[3][1]`),
/// so that a refusal names the field and not only a column.
fn path_at(json: &[u8], at: usize) -> String {
    enum Frame {
        Object { key: String, expecting_key: bool },
        Array { index: usize },
    }
    let mut stack: Vec<Frame> = Vec::new();
    let (mut in_string, mut escaped, mut text) = (false, false, Vec::new());
    for &b in &json[..at.min(json.len())] {
        if in_string {
            match (escaped, b) {
                (true, _) => escaped = false,
                (false, b'\\') => escaped = true,
                (false, b'"') => {
                    in_string = false;
                    if let Some(Frame::Object {
                        key,
                        expecting_key: expecting @ true,
                    }) = stack.last_mut()
                    {
                        *key = String::from_utf8_lossy(&text).into_owned();
                        *expecting = false;
                    }
                }
                (false, _) => text.push(b),
            }
            continue;
        }
        match b {
            b'"' => {
                in_string = true;
                text.clear();
            }
            b'{' => stack.push(Frame::Object {
                key: String::new(),
                expecting_key: true,
            }),
            b'[' => stack.push(Frame::Array { index: 0 }),
            b'}' | b']' => {
                stack.pop();
            }
            b',' => match stack.last_mut() {
                Some(Frame::Array { index }) => *index += 1,
                Some(Frame::Object { expecting_key, .. }) => *expecting_key = true,
                None => {}
            },
            _ => {}
        }
    }
    let mut path = String::new();
    for frame in &stack {
        match frame {
            Frame::Object { key, .. } if !key.is_empty() => {
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(key);
            }
            Frame::Object { .. } => {}
            Frame::Array { index } => path.push_str(&format!("[{index}]")),
        }
    }
    if path.is_empty() {
        "the top level".into()
    } else {
        path
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_parse_error_is_placed_by_its_path() {
        let json = br#"{"format":"x","state":{"a":[1,2,{"b":"q\"}","c":[7,"oops"]}]}}"#;
        let at = json
            .windows(6)
            .position(|w| w == b"\"oops\"")
            .unwrap_or_default();
        assert_eq!(path_at(json, at), "state.a[2].c[1]");
        assert_eq!(path_at(json, 1), "the top level");
        // serde_json's own position of a type error lands on the same field.
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct Inner {
            b: String,
            c: Vec<u64>,
        }
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct State {
            a: (u64, u64, Inner),
        }
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct File {
            format: String,
            state: State,
        }
        let e = serde_json::from_slice::<File>(json)
            .err()
            .map(|e| path_at(json, offset(json, e.line(), e.column())));
        assert_eq!(e.as_deref(), Some("state.a[2].c[1]"));
    }
}
