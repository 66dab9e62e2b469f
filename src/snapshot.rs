//! The state of a running model as a flat list of numbers, for FMU-state serialization: each
//! part writes its numbers in a fixed order and reads them back in the same order.

use crate::error::{Error, Result};

/// Reads the numbers back in the order they were written; running short is an error.
pub struct Reader<'a> {
    data: &'a [f64],
    at: usize,
}

impl<'a> Reader<'a> {
    pub fn new(data: &'a [f64]) -> Reader<'a> {
        Reader { data, at: 0 }
    }

    pub fn number(&mut self) -> Result<f64> {
        let v = *self.data.get(self.at).ok_or_else(|| Error::SavedState { reason: format!("the state ends after {} numbers", self.data.len()) })?;
        self.at += 1;
        Ok(v)
    }

    pub fn fill(&mut self, out: &mut [f64]) -> Result<()> {
        for v in out {
            *v = self.number()?;
        }
        Ok(())
    }

    /// Whether every number was read.
    pub fn finished(&self) -> bool {
        self.at == self.data.len()
    }
}
