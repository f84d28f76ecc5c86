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

/// `text` as one CSV field (RFC 4180): quoted when it holds a comma, a quote or a line break
/// (quotes doubled), and, when it starts with `=`, `+`, `-`, `@`, a tab or a carriage return,
/// prefixed with `'` and quoted, so a spreadsheet shows a joint named `=HYPERLINK(…)` as text
/// instead of running it as a formula. Numbers are written as they are, not through this.
pub fn csv_field(text: &str) -> std::borrow::Cow<'_, str> {
    let formula = text.starts_with(['=', '+', '-', '@', '\t', '\r']);
    if !formula && !text.contains([',', '"', '\n', '\r']) {
        return text.into();
    }
    let mut s = String::with_capacity(text.len() + 4);
    s.push('"');
    if formula {
        s.push('\'');
    }
    s.push_str(&text.replace('"', "\"\""));
    s.push('"');
    s.into()
}

/// A CSV record of text fields (see [`csv_field`]), without the line end.
pub fn csv_record<'a>(fields: impl IntoIterator<Item = &'a str>) -> String {
    fields
        .into_iter()
        .map(csv_field)
        .collect::<Vec<_>>()
        .join(",")
}

/// A matrix with row and column labels, columns aligned.
pub fn matrix(
    title: &str,
    rows: &[String],
    cols: &[String],
    value: impl Fn(usize, usize) -> f64,
) -> String {
    let rows: Vec<String> = rows
        .iter()
        .map(|r| urdyn_urdf::one_line(r).into_owned())
        .collect();
    let cols: Vec<String> = cols
        .iter()
        .map(|c| urdyn_urdf::one_line(c).into_owned())
        .collect();
    let cells: Vec<Vec<String>> = (0..rows.len())
        .map(|r| (0..cols.len()).map(|c| num(value(r, c))).collect())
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

/// `eprintln!` that never panics: a standard error that cannot be written (a full device, a
/// closed descriptor) loses the message but not the exit status.
#[macro_export]
macro_rules! errln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

/// Writes `text` to standard output; a closed pipe ends the program quietly with exit status
/// 2, any other write error (e.g. `> /dev/full`) with a one-line error and exit status 2.
pub fn write_stdout(text: &str) {
    if let Err(e) = print(text) {
        errln!("error: {}", e.message);
        std::process::exit(2);
    }
}

/// Writes `text` to standard output. A closed pipe (`urdyn … | head`) ends the program
/// quietly with exit status 2; any other write error (e.g. a full disk) is an error.
pub fn print(text: &str) -> Result<(), crate::error::CliError> {
    use std::io::Write as _;
    crate::output::check_stdout_open()?;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(2),
        Err(e) => Err(crate::error::CliError::new(format!(
            "cannot write to standard output: {e}"
        ))),
    }
}
