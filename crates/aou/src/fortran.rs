//! Fortran numbers as ATB prints them.
//!
//! Real fields are `Fw.d`, `Ew.d` or `Dw.d`: `0.1289D+03` and `0.1289E+03` are
//! the same number, and a three-digit exponent drops its letter
//! (`0.1234-105`). An all-blank field is 0 on input, and a field too narrow
//! for its value prints as asterisks (`****`). Wide fields usually leave blanks
//! between numbers, but not always (`0.0.102E+020.000E+00`, `10--10`), so the
//! card parsers read fixed columns where the layout is known and fall back to
//! [`split_numbers`], which splits run-together numbers the way a reader of the
//! printout would.

use nom::{
    branch::alt,
    bytes::complete::{tag, take_while, take_while1, take_while_m_n},
    character::complete::{one_of, satisfy},
    combinator::{opt, recognize},
    sequence::pair,
    IResult, Parser,
};

use crate::text::{decode, is_space, trim};

/// Why a field did not read as a number.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NumberError {
    #[error("field is blank")]
    Blank,
    #[error("field overflowed when ATB printed it ({0:?})")]
    Overflow(String),
    #[error("expected a number, found {0:?}")]
    NotANumber(String),
}

fn mantissa(i: &[u8]) -> IResult<&[u8], &[u8]> {
    recognize(pair(
        opt(one_of("+-")),
        alt((
            recognize((
                take_while1(|c: u8| c.is_ascii_digit()),
                opt(pair(tag("."), take_while(|c: u8| c.is_ascii_digit()))),
            )),
            recognize(pair(tag("."), take_while1(|c: u8| c.is_ascii_digit()))),
        )),
    ))
    .parse(i)
}

/// Exponent digits: two, or a third one unless it starts the next number
/// (`E+020.000` is `E+02` followed by `0.000`). The output is always a
/// prefix of the input and the rest its suffix, as nom's `recognize` needs.
fn exponent_digits(i: &[u8]) -> IResult<&[u8], &[u8]> {
    let n = i.iter().take(3).take_while(|c| c.is_ascii_digit()).count();
    if n == 0 {
        return Err(nom::Err::Error(nom::error::Error::new(
            i,
            nom::error::ErrorKind::Digit,
        )));
    }
    let take = if n == 3 && i.get(3) == Some(&b'.') {
        2
    } else {
        n
    };
    let (out, rest) = i.split_at(take.min(i.len()));
    Ok((rest, out))
}

fn exponent(i: &[u8]) -> IResult<&[u8], &[u8]> {
    alt((
        recognize((
            satisfy(|c| matches!(c, 'E' | 'e' | 'D' | 'd')),
            opt(one_of("+-")),
            exponent_digits,
        )),
        // Letterless three-digit exponent: 0.1234-105
        recognize((
            one_of("+-"),
            take_while_m_n(3, 3, |c: u8| c.is_ascii_digit()),
        )),
    ))
    .parse(i)
}

/// One Fortran real at the start of `i` (nom parser). Returns the value and
/// the rest of the input.
pub fn real(i: &[u8]) -> IResult<&[u8], f64> {
    let (rest, text) = recognize(pair(mantissa, opt(exponent))).parse(i)?;
    Ok((rest, to_f64(text)))
}

fn to_f64(text: &[u8]) -> f64 {
    // Fast path: plain decimals and `E` exponents are what Rust's parser
    // reads as they stand (it accepts `5.` and `.5`).
    let plain = text.iter().enumerate().all(|(k, c)| {
        c.is_ascii_digit()
            || *c == b'.'
            || *c == b'E'
            || *c == b'e'
            || ((*c == b'+' || *c == b'-')
                && (k == 0 || matches!(text.get(k - 1), Some(b'E' | b'e'))))
    });
    if plain {
        if let Some(v) = std::str::from_utf8(text)
            .ok()
            .and_then(|t| t.parse::<f64>().ok())
        {
            return v;
        }
    }
    // Normalise `D` exponents and letterless exponents for Rust's parser.
    let mut s = String::with_capacity(text.len() + 1);
    let mut seen_digit_or_dot = false;
    for (k, &c) in text.iter().enumerate() {
        match c {
            b'D' | b'd' | b'e' => s.push('E'),
            b'+' | b'-' if k > 0 && seen_digit_or_dot && !s.ends_with('E') => {
                s.push('E');
                s.push(c as char);
            }
            _ => {
                if c.is_ascii_digit() || c == b'.' {
                    seen_digit_or_dot = true;
                }
                s.push(c as char)
            }
        }
    }
    if s.ends_with('.') {
        s.push('0');
    }
    let s = if s.starts_with('.') || s.starts_with("-.") || s.starts_with("+.") {
        s.replacen('.', "0.", 1)
    } else {
        s
    };
    s.parse::<f64>().unwrap_or(f64::NAN)
}

/// A whole field read as a real: blanks around it are allowed, nothing else.
/// A blank field is an error here; use [`field_real_or_zero`] where the
/// Fortran input rule (blank is 0) applies.
pub fn field_real(b: &[u8]) -> Result<f64, NumberError> {
    let t = trim(b);
    if t.is_empty() {
        return Err(NumberError::Blank);
    }
    if t.iter().all(|c| *c == b'*') {
        return Err(NumberError::Overflow(decode(t)));
    }
    match real(t) {
        Ok((rest, v)) if rest.is_empty() && v.is_finite() => Ok(v),
        _ => Err(NumberError::NotANumber(decode(t))),
    }
}

pub fn field_real_or_zero(b: &[u8]) -> Result<f64, NumberError> {
    match field_real(b) {
        Err(NumberError::Blank) => Ok(0.0),
        r => r,
    }
}

/// A whole field read as an integer (`Iw`); blanks around it allowed.
pub fn field_int(b: &[u8]) -> Result<i64, NumberError> {
    let t = trim(b);
    if t.is_empty() {
        return Err(NumberError::Blank);
    }
    if t.iter().all(|c| *c == b'*') {
        return Err(NumberError::Overflow(decode(t)));
    }
    let (sign, digits) = match t {
        [b'-', rest @ ..] => (-1, rest),
        [b'+', rest @ ..] => (1, rest),
        _ => (1, t),
    };
    if digits.is_empty() || digits.len() > 18 || !digits.iter().all(|c| c.is_ascii_digit()) {
        return Err(NumberError::NotANumber(decode(t)));
    }
    let mut v: i64 = 0;
    for d in digits {
        v = v * 10 + i64::from(d - b'0');
    }
    Ok(sign * v)
}

pub fn field_int_or_zero(b: &[u8]) -> Result<i64, NumberError> {
    match field_int(b) {
        Err(NumberError::Blank) => Ok(0),
        r => r,
    }
}

/// Split fixed-width fields: `widths` from `start` (0-based), e.g. `5F15.4`
/// is `fixed_fields(line, 0, &[15; 5])`.
pub fn fixed_fields<'a>(line: &'a [u8], start: usize, widths: &[usize]) -> Vec<&'a [u8]> {
    let mut out = Vec::with_capacity(widths.len());
    let mut at = start;
    for w in widths {
        let end = (at + w).min(line.len());
        let s = at.min(end);
        out.push(line.get(s..end).unwrap_or(&[]));
        at += w;
    }
    out
}

/// Every number in a free-form stretch of text, splitting run-together
/// numbers (`-0.5-1.25` → −0.5, −1.25; `0.0.102E+02` → 0.0, 0.102E+02).
/// Returns the numbers with their 0-based byte offsets, or the offset and text
/// of the first thing that is not a number.
pub fn split_numbers(b: &[u8]) -> Result<Vec<(usize, f64)>, (usize, String)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let Some(c) = b.get(i) else { break };
        if is_space(*c) {
            i += 1;
            continue;
        }
        let rest = b.get(i..).unwrap_or(&[]);
        if rest.first() == Some(&b'*') {
            let n = rest.iter().take_while(|c| **c == b'*').count();
            out.push((i, f64::NAN));
            i += n;
            continue;
        }
        match real(rest) {
            Ok((after, v)) => {
                let used = rest.len() - after.len();
                // A number must end at a blank, a sign, a dot or the line end.
                match after.first() {
                    None => {}
                    Some(n) if is_space(*n) || matches!(n, b'+' | b'-' | b'.' | b'*') => {}
                    Some(n) if n.is_ascii_digit() => {}
                    Some(_) => {
                        let end = rest.iter().position(|c| is_space(*c)).unwrap_or(rest.len());
                        return Err((i, decode(rest.get(..end).unwrap_or(rest))));
                    }
                }
                out.push((i, v));
                i += used.max(1);
            }
            Err(_) => {
                let end = rest.iter().position(|c| is_space(*c)).unwrap_or(rest.len());
                return Err((i, decode(rest.get(..end).unwrap_or(rest))));
            }
        }
    }
    Ok(out)
}

/// Numbers only, without offsets (see [`split_numbers`]).
pub fn numbers(b: &[u8]) -> Result<Vec<f64>, (usize, String)> {
    split_numbers(b).map(|v| v.into_iter().map(|(_, x)| x).collect())
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn reals() {
        assert_eq!(field_real(b"  34.772 "), Ok(34.772));
        assert_eq!(field_real(b"0.1289D+03"), Ok(128.9));
        assert_eq!(field_real(b"-.498E-06"), Ok(-0.498e-6));
        assert_eq!(field_real(b"0.1234-105"), Ok(0.1234e-105));
        assert_eq!(field_real(b"5."), Ok(5.0));
        assert_eq!(field_real(b"-0.000D+00"), Ok(-0.0));
        assert!(matches!(
            field_real(b" ******"),
            Err(NumberError::Overflow(_))
        ));
        assert_eq!(field_real(b"   "), Err(NumberError::Blank));
        assert!(matches!(
            field_real(b"1.0x"),
            Err(NumberError::NotANumber(_))
        ));
        assert_eq!(field_real_or_zero(b"   "), Ok(0.0));
    }

    #[test]
    fn ints() {
        assert_eq!(field_int(b"  -10"), Ok(-10));
        assert_eq!(field_int(b"  16 "), Ok(16));
        assert!(field_int(b"1.0").is_err());
        assert_eq!(field_int_or_zero(b"    "), Ok(0));
    }

    #[test]
    fn run_together() {
        let v = numbers(b"   0.0.102E+020.000E+000.000E+00  0.000E+000.144E+000.144E+00").unwrap();
        assert_eq!(v, vec![0.0, 10.2, 0.0, 0.0, 0.0, 0.144, 0.144]);
        let v = numbers(b"0.0.102E+02-.498E-06-.389E-05").unwrap();
        assert_eq!(v, vec![0.0, 10.2, -0.498e-6, -0.389e-5]);
        assert_eq!(numbers(b"1.5-2.5 3").unwrap(), vec![1.5, -2.5, 3.0]);
        assert!(numbers(b"1.0 abc").is_err());
    }

    /// Regression (found by the mutation suite): a three-digit exponent at
    /// the very end of the input made the recogniser return a slice that was
    /// not a suffix of its input, and nom's offset arithmetic overflowed.
    #[test]
    fn three_digit_exponent_at_end_of_input() {
        assert_eq!(field_real(b"1.0E+123"), Ok(1.0e123));
        assert_eq!(numbers(b"0.5E-100").unwrap(), vec![0.5e-100]);
        assert_eq!(numbers(b"0.5E-10").unwrap(), vec![0.5e-10]);
        assert_eq!(numbers(b"0.5E-1").unwrap(), vec![0.05]);
        assert_eq!(numbers(b"0.5E+").ok(), None);
    }

    #[test]
    fn fixed() {
        let f = fixed_fields(b"0      2- 17         10--10", 1, &[7, 1, 3, 11, 1, 3]);
        assert_eq!(field_int(f[0]), Ok(2));
        assert_eq!(field_int(f[2]), Ok(17));
        assert_eq!(field_int(f[3]), Ok(10));
        assert_eq!(field_int(f[5]), Ok(-10));
    }
}
