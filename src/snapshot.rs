//! The state of a running model as a flat list of numbers, for FMU-state serialization: each
//! part describes its numbers once, in one order (`Numbers`), and one pass over that description
//! writes them out (`Writer`) or reads them back (`Reader`).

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

/// One pass over a state's numbers in their one order: writing them out or reading them back.
pub trait Pass {
    fn number(&mut self, x: &mut f64) -> Result<()>;

    fn numbers(&mut self, xs: &mut [f64]) -> Result<()> {
        xs.iter_mut().try_for_each(|x| self.number(x))
    }
}

/// A part of a saved state, its numbers described once for both directions.
pub trait Numbers {
    /// Passes every number in its order.
    fn each_number(&mut self, pass: &mut dyn Pass) -> Result<()>;

    /// Appends its numbers to `out`.
    fn save(&self, out: &mut Vec<f64>)
    where
        Self: Clone,
    {
        self.clone().each_number(&mut Writer(out)).expect("writing numbers out does not fail");
    }

    /// Reads its numbers back from `r`, in the order `save` wrote them.
    fn load(&mut self, r: &mut Reader) -> Result<()> {
        self.each_number(r)
    }
}

/// Writes the numbers out.
pub struct Writer<'a>(pub &'a mut Vec<f64>);

impl Pass for Writer<'_> {
    fn number(&mut self, x: &mut f64) -> Result<()> {
        self.0.push(*x);
        Ok(())
    }
}

impl Pass for Reader<'_> {
    fn number(&mut self, x: &mut f64) -> Result<()> {
        *x = Reader::number(self)?;
        Ok(())
    }
}
