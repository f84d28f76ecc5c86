//! Plain-text rendering of labelled vectors and matrices.

use std::fmt::Write;

/// Formats a number compactly with 6 significant digits (`0.000123457`, `1234.57`,
/// `1.23457e-7`); zero is `0`.
pub fn num(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let a = x.abs();
    if (1e-4..1e6).contains(&a) {
        let decimals = (5 - a.log10().floor() as i32).max(0) as usize;
        let s = format!("{x:.decimals$}");
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.')
        } else {
            &s
        };
        if s == "-0" { "0".into() } else { s.into() }
    } else {
        format!("{:.5e}", x)
    }
}

/// [`num`], with values within rounding of zero relative to `scale` (the largest magnitude
/// of the matrix or vector they belong to: `|x| ≤ 1e-13·scale`) shown as `0`.
pub fn num_in(x: f64, scale: f64) -> String {
    if x.abs() <= 1e-13 * scale {
        "0".into()
    } else {
        num(x)
    }
}

/// A matrix with row and column labels, columns aligned.
pub fn matrix(
    title: &str,
    rows: &[String],
    cols: &[String],
    value: impl Fn(usize, usize) -> f64,
) -> String {
    let scale = (0..rows.len())
        .flat_map(|r| (0..cols.len()).map(move |c| (r, c)))
        .fold(0.0f64, |m, (r, c)| m.max(value(r, c).abs()));
    let cells: Vec<Vec<String>> = (0..rows.len())
        .map(|r| {
            (0..cols.len())
                .map(|c| num_in(value(r, c), scale))
                .collect()
        })
        .collect();
    let lw = rows.iter().map(|r| r.chars().count()).max().unwrap_or(0);
    let widths: Vec<usize> = (0..cols.len())
        .map(|c| {
            cells
                .iter()
                .map(|row| row[c].len())
                .chain([cols[c].chars().count()])
                .max()
                .unwrap_or(1)
        })
        .collect();
    let mut s = String::new();
    writeln!(s, "{title}").unwrap();
    write!(s, "  {:lw$}", "").unwrap();
    for (c, w) in cols.iter().zip(&widths) {
        write!(s, "  {c:>w$}").unwrap();
    }
    s.push('\n');
    for (r, label) in rows.iter().enumerate() {
        write!(s, "  {label:<lw$}").unwrap();
        for (c, w) in widths.iter().enumerate() {
            write!(s, "  {:>w$}", cells[r][c]).unwrap();
        }
        s.push('\n');
    }
    s
}

/// Writes formatted text to standard output through [`write_stdout`] (`print!` that never
/// panics on a closed pipe or a full disk).
#[macro_export]
macro_rules! out {
    ($($arg:tt)*) => { $crate::format::write_stdout(&format!($($arg)*)) };
}

/// [`out!`] with a newline.
#[macro_export]
macro_rules! outln {
    ($($arg:tt)*) => { $crate::format::write_stdout(&format!("{}\n", format!($($arg)*))) };
}

/// Writes `text` to standard output; a closed pipe ends the program quietly with exit status
/// 2, any other write error (e.g. `> /dev/full`) with a one-line error and exit status 2.
pub fn write_stdout(text: &str) {
    if let Err(e) = print(text) {
        eprintln!("error: {}", e.message);
        std::process::exit(2);
    }
}

/// Writes `text` to standard output. A closed pipe (`urdyn … | head`) ends the program
/// quietly with exit status 2; any other write error (e.g. a full disk) is an error.
pub fn print(text: &str) -> Result<(), crate::error::CliError> {
    use std::io::Write as _;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(2),
        Err(e) => Err(crate::error::CliError::new(format!(
            "cannot write to standard output: {e}"
        ))),
    }
}
