//! Angles of a gear-train file given as a number or as an arithmetic expression of the train's
//! design parameters (`[[parameter]]`), in degrees: `installation_angle_deg = "180 - alpha_p / 2"`
//! (+, -, *, / and parentheses).
//! This keeps a layout described by a few design angles (the shaft angles of [Rashidi & Krantz 1992] Table I)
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

/// A parsed angle expression over the design parameters, in degrees; a parameter is referred to
/// by its position in the train's `[[parameter]]` list.
#[derive(Debug, Clone, PartialEq)]
pub enum Expression {
    Number(f64),
    Parameter(usize),
    Negative(Box<Expression>),
    Sum(Box<Expression>, Box<Expression>),
    Difference(Box<Expression>, Box<Expression>),
    Product(Box<Expression>, Box<Expression>),
    Quotient(Box<Expression>, Box<Expression>),
}

impl Expression {
    /// Parses `text` with `names` the design parameters it may name.
    pub fn parse(text: &str, names: &[&str]) -> Result<Expression, String> {
        let mut parser = Parser { text: text.as_bytes(), at: 0, names };
        let expression = parser.expression().map_err(|e| format!("in \"{text}\": {e}"))?;
        if parser.peek().is_some() {
            return Err(format!("in \"{text}\": unexpected text at position {}", parser.at + 1));
        }
        Ok(expression)
    }

    /// The value in degrees with the design parameters at `values_deg` (degrees).
    pub fn evaluate(&self, values_deg: &[f64]) -> f64 {
        match self {
            Expression::Number(x) => *x,
            Expression::Parameter(i) => values_deg[*i],
            Expression::Negative(a) => -a.evaluate(values_deg),
            Expression::Sum(a, b) => a.evaluate(values_deg) + b.evaluate(values_deg),
            Expression::Difference(a, b) => a.evaluate(values_deg) - b.evaluate(values_deg),
            Expression::Product(a, b) => a.evaluate(values_deg) * b.evaluate(values_deg),
            Expression::Quotient(a, b) => a.evaluate(values_deg) / b.evaluate(values_deg),
        }
    }
}

struct Parser<'a> {
    text: &'a [u8],
    at: usize,
    names: &'a [&'a str],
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

    fn expression(&mut self) -> Result<Expression, String> {
        let mut value = self.term()?;
        while let Some(op @ (b'+' | b'-')) = self.peek() {
            self.at += 1;
            let rhs = Box::new(self.term()?);
            value = if op == b'+' { Expression::Sum(Box::new(value), rhs) } else { Expression::Difference(Box::new(value), rhs) };
        }
        Ok(value)
    }

    fn term(&mut self) -> Result<Expression, String> {
        let mut value = self.factor()?;
        while let Some(op @ (b'*' | b'/')) = self.peek() {
            self.at += 1;
            let rhs = Box::new(self.factor()?);
            value = if op == b'*' { Expression::Product(Box::new(value), rhs) } else { Expression::Quotient(Box::new(value), rhs) };
        }
        Ok(value)
    }

    fn factor(&mut self) -> Result<Expression, String> {
        match self.peek() {
            Some(b'-') => {
                self.at += 1;
                Ok(Expression::Negative(Box::new(self.factor()?)))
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
                number.parse().map(Expression::Number).map_err(|_| format!("'{number}' is not a number"))
            }
            Some(c) if c.is_ascii_alphabetic() => {
                let start = self.at;
                while self.at < self.text.len() && (self.text[self.at].is_ascii_alphanumeric() || self.text[self.at] == b'_') {
                    self.at += 1;
                }
                let name = std::str::from_utf8(&self.text[start..self.at]).expect("ASCII");
                self.names.iter().position(|n| *n == name).map(Expression::Parameter).ok_or_else(|| {
                    format!("unknown parameter '{name}' (parameters: {})", if self.names.is_empty() { "none".into() } else { self.names.join(", ") })
                })
            }
            Some(c) => Err(format!("unexpected '{}' at position {}", c as char, self.at + 1)),
            None => Err("the expression ends early".into()),
        }
    }
}
