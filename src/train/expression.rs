//! Angles of a gear-train file given as a number or as an arithmetic expression of the train's
//! design parameters (`[[parameter]]`), in degrees: `installation_angle_deg = "180 - alpha_p / 2"`.
//! This keeps a layout described by a few design angles (the shaft angles of seed 000 Table I)
//! a set of ordinary meshes, with those angles as FMU parameters.

use serde::Deserialize;

#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(untagged)]
pub enum Angle {
    Value(f64),
    Expression(String),
}

impl Default for Angle {
    fn default() -> Angle {
        Angle::Value(0.0)
    }
}

/// A design parameter: an angle the train's expressions may name.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DesignParameter {
    pub name: String,
    pub value_deg: f64,
    #[serde(default)]
    pub description: String,
}

struct Parser<'a> {
    text: &'a [u8],
    at: usize,
    parameters: &'a [DesignParameter],
}

impl Parser<'_> {
    fn skip_space(&mut self) {
        while self.at < self.text.len() && self.text[self.at].is_ascii_whitespace() {
            self.at += 1;
        }
    }

    fn peek(&mut self) -> Option<u8> {
        self.skip_space();
        self.text.get(self.at).copied()
    }

    fn expression(&mut self) -> Result<f64, String> {
        let mut value = self.term()?;
        while let Some(op @ (b'+' | b'-')) = self.peek() {
            self.at += 1;
            let rhs = self.term()?;
            value = if op == b'+' { value + rhs } else { value - rhs };
        }
        Ok(value)
    }

    fn term(&mut self) -> Result<f64, String> {
        let mut value = self.factor()?;
        while let Some(op @ (b'*' | b'/')) = self.peek() {
            self.at += 1;
            let rhs = self.factor()?;
            value = if op == b'*' { value * rhs } else { value / rhs };
        }
        Ok(value)
    }

    fn factor(&mut self) -> Result<f64, String> {
        match self.peek() {
            Some(b'-') => {
                self.at += 1;
                Ok(-self.factor()?)
            }
            Some(b'(') => {
                self.at += 1;
                let value = self.expression()?;
                if self.peek() != Some(b')') {
                    return Err(format!("')' expected at position {}", self.at + 1));
                }
                self.at += 1;
                Ok(value)
            }
            Some(c) if c.is_ascii_digit() || c == b'.' => {
                let start = self.at;
                while self.at < self.text.len() && (self.text[self.at].is_ascii_digit() || matches!(self.text[self.at], b'.' | b'e' | b'E')) {
                    self.at += 1;
                }
                let number = std::str::from_utf8(&self.text[start..self.at]).expect("ASCII");
                number.parse().map_err(|_| format!("'{number}' is not a number"))
            }
            Some(c) if c.is_ascii_alphabetic() => {
                let start = self.at;
                while self.at < self.text.len() && (self.text[self.at].is_ascii_alphanumeric() || self.text[self.at] == b'_') {
                    self.at += 1;
                }
                let name = std::str::from_utf8(&self.text[start..self.at]).expect("ASCII");
                self.parameters.iter().find(|p| p.name == name).map(|p| p.value_deg).ok_or_else(|| {
                    let known: Vec<&str> = self.parameters.iter().map(|p| p.name.as_str()).collect();
                    format!("unknown parameter '{name}' (parameters: {})", if known.is_empty() { "none".into() } else { known.join(", ") })
                })
            }
            Some(c) => Err(format!("unexpected '{}' at position {}", c as char, self.at + 1)),
            None => Err("the expression ends early".into()),
        }
    }
}

impl Angle {
    /// The angle in degrees.
    pub fn degrees(&self, parameters: &[DesignParameter]) -> Result<f64, String> {
        match self {
            Angle::Value(v) => Ok(*v),
            Angle::Expression(text) => {
                let mut parser = Parser { text: text.as_bytes(), at: 0, parameters };
                let value = parser.expression().map_err(|e| format!("in \"{text}\": {e}"))?;
                if parser.peek().is_some() {
                    return Err(format!("in \"{text}\": unexpected text at position {}", parser.at + 1));
                }
                if value.is_finite() {
                    Ok(value)
                } else {
                    Err(format!("\"{text}\" is not finite"))
                }
            }
        }
    }

    pub fn is_expression(&self) -> bool {
        matches!(self, Angle::Expression(_))
    }
}
