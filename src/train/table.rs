//! Tabulated mesh excitation: stiffness and static TE at positions over the mesh cycle, one
//! block per torque, as a loaded-tooth-contact program writes them ([Nilsson 2013] sec. 3.3: LDP
//! results at 50 positions per mesh cycle, one table per torque).
//!
//! CSV, `#` starts a comment, a header line names the columns:
//!
//! ```text
//! position,stiffness,ste            one table: position in [0, 1) of the mesh cycle, N/m, m
//! torque,position,stiffness,ste     one block per torque (N m on the driving gear), ascending
//! ```
//!
//! Every block holds the same positions, strictly increasing.

use crate::error::Error;
use std::path::Path;

#[derive(Debug, Clone, PartialEq)]
pub struct MeshTable {
    /// The file as the gear-train file names it.
    pub file: String,
    /// Fractions of the mesh cycle, strictly increasing in [0, 1).
    pub positions: Vec<f64>,
    /// Torque of each block, ascending; None for a table without a torque column.
    pub torques: Option<Vec<f64>>,
    /// Per block, per position.
    pub stiffness: Vec<Vec<f64>>,
    pub ste: Vec<Vec<f64>>,
}

/// Table paths stay inside the FMU's resources: relative, without `..`.
pub fn check_relative(file: &str) -> Result<(), String> {
    let path = Path::new(file);
    if path.is_absolute() || path.components().any(|c| matches!(c, std::path::Component::ParentDir)) {
        Err(format!("table = \"{file}\" must be a path relative to the gear-train file, without '..'"))
    } else {
        Ok(())
    }
}

fn at_line(file: &str, line: usize, message: String) -> Error {
    Error::InvalidTrain { file: Some(file.to_string()), entry: format!("line {line}"), message }
}

impl MeshTable {
    pub fn read(path: &Path, file: &str) -> Result<MeshTable, Error> {
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| Error::Read { file: shown.clone(), message: e.to_string() })?;
        MeshTable::parse(&text, &shown, file)
    }

    pub fn parse(text: &str, shown: &str, file: &str) -> Result<MeshTable, Error> {
        let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.split('#').next().unwrap_or("").trim())).filter(|(_, l)| !l.is_empty());
        let (header_line, header) = lines.next().ok_or_else(|| at_line(shown, 1, "the table is empty".into()))?;
        let columns: Vec<&str> = header.split(',').map(str::trim).collect();
        let with_torque = match columns.as_slice() {
            ["position", "stiffness", "ste"] => false,
            ["torque", "position", "stiffness", "ste"] => true,
            _ => return Err(at_line(shown, header_line, format!("header '{header}' must be 'position,stiffness,ste' or 'torque,position,stiffness,ste'"))),
        };
        // Rows: (line, torque, position, stiffness, ste).
        let mut rows = Vec::new();
        for (line, row) in lines {
            let values: Vec<f64> = row
                .split(',')
                .map(|v| v.trim().parse::<f64>().map_err(|_| at_line(shown, line, format!("'{}' is not a number", v.trim()))))
                .collect::<Result<_, _>>()?;
            if values.len() != columns.len() {
                return Err(at_line(shown, line, format!("{} values, the header names {} columns", values.len(), columns.len())));
            }
            if let Some(v) = values.iter().find(|v| !v.is_finite()) {
                return Err(at_line(shown, line, format!("{v} is not a finite number")));
            }
            let (torque, rest) = if with_torque { (values[0], &values[1..]) } else { (0.0, &values[..]) };
            let (position, stiffness, ste) = (rest[0], rest[1], rest[2]);
            if !(0.0..1.0).contains(&position) {
                return Err(at_line(shown, line, format!("position {position} must lie in [0, 1) (a fraction of the mesh cycle)")));
            }
            if stiffness <= 0.0 {
                return Err(at_line(shown, line, format!("stiffness {stiffness} must be > 0")));
            }
            rows.push((line, torque, position, stiffness, ste));
        }
        if rows.is_empty() {
            return Err(at_line(shown, header_line, "the table has no rows".into()));
        }
        // Blocks of consecutive rows with one torque.
        let mut table =
            MeshTable { file: file.to_string(), positions: Vec::new(), torques: with_torque.then(Vec::new), stiffness: Vec::new(), ste: Vec::new() };
        let mut block_positions: Vec<f64> = Vec::new();
        let mut previous: Option<(usize, f64)> = None;
        for &(line, torque, position, stiffness, ste) in &rows {
            match previous {
                Some((_, t)) if t == torque => {
                    let last = *block_positions.last().expect("a block has a row");
                    if position <= last {
                        return Err(at_line(shown, line, format!("position {position} after {last}: positions must increase strictly")));
                    }
                }
                Some((_, t)) if torque < t => {
                    return Err(at_line(shown, line, format!("torque {torque} after {t}: the torque blocks must ascend")));
                }
                _ => {
                    if let Some((end, _)) = previous {
                        table.close_block(&mut block_positions, shown, end)?;
                    }
                    if let Some(torques) = table.torques.as_mut() {
                        torques.push(torque);
                    }
                    table.stiffness.push(Vec::new());
                    table.ste.push(Vec::new());
                }
            }
            block_positions.push(position);
            table.stiffness.last_mut().expect("a block is open").push(stiffness);
            table.ste.last_mut().expect("a block is open").push(ste);
            previous = Some((line, torque));
        }
        table.close_block(&mut block_positions, shown, previous.expect("rows exist").0)?;
        Ok(table)
    }

    /// Checks a finished block's positions against the first block's (which it defines).
    fn close_block(&mut self, positions: &mut Vec<f64>, shown: &str, last_line: usize) -> Result<(), Error> {
        if positions.len() < 2 {
            return Err(at_line(shown, last_line, "a table needs at least two positions per torque".into()));
        }
        if self.positions.is_empty() {
            self.positions = positions.clone();
        } else if *positions != self.positions {
            return Err(at_line(shown, last_line, "this torque block has other positions than the first block".into()));
        }
        positions.clear();
        Ok(())
    }

    /// Stiffness and static TE at every position for a torque, interpolated linearly between
    /// the two neighbouring blocks (held at the first and last block outside their range).
    pub fn at_torque(&self, torque: f64) -> (Vec<f64>, Vec<f64>) {
        match &self.torques {
            Some(torques) => (blend(torques, &self.stiffness, torque), blend(torques, &self.ste, torque)),
            None => (self.stiffness[0].clone(), self.ste[0].clone()),
        }
    }
}

/// Blocks of values at ascending torques, interpolated linearly at a torque between its two
/// neighbours (held at the first and last block outside their range).
pub fn blend(torques: &[f64], blocks: &[Vec<f64>], torque: f64) -> Vec<f64> {
    let upper = torques.partition_point(|&t| t < torque);
    if upper == 0 {
        return blocks[0].clone();
    }
    if upper == torques.len() {
        return blocks[upper - 1].clone();
    }
    let (t0, t1) = (torques[upper - 1], torques[upper]);
    let w = (torque - t0) / (t1 - t0);
    blocks[upper - 1].iter().zip(&blocks[upper]).map(|(x, y)| x + w * (y - x)).collect()
}
