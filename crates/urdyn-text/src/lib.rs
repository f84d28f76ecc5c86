//! Names and text from a robot file as they appear in generated code: one function per
//! target and kind of place, each a whitelist (identifiers, file names) or a complete escape
//! (comments, string literals, TOML), so a URDF can never add code, directives or doc tests
//! to what urdyn writes.
//!
//! Every name a URDF holds (robot, link, joint and frame names), the file it came from and
//! the options a user typed reach `urdyn codegen`, `Model.compile()` and `urdyn derive
//! --emit` only through this crate:
//!
//! * [`comment`]: text inert in a C block or line comment (also under `-trigraphs`), a Rust
//!   `//`, `//!` or `///` comment (no Markdown code, links or HTML for rustdoc), a TOML or
//!   Python `#` comment, a Python docstring and a Markdown line. One line, printable ASCII
//!   from a short list; every other character is written as `(U+XXXX)`.
//! * [`identifier`]: a C and Rust identifier (`[a-z0-9_]`, starting with a letter, at most
//!   [`MAX_IDENTIFIER`] bytes), also safe as a file name.
//! * [`cargo_package`]: a package name `cargo` accepts (not a keyword or a reserved name).
//! * [`rust_string`], [`toml_string`]: string literals that denote exactly the text.
//! * [`c_include_name`]: whether a file name can stand in `#include "…"` as written.

use std::fmt::Write;

/// The longest identifier [`identifier`] returns, in bytes.
pub const MAX_IDENTIFIER: usize = 64;

/// The longest text [`comment`] keeps, in characters; the rest is counted, not written.
pub const MAX_COMMENT: usize = 200;

/// Characters [`comment`] writes as they are: letters, digits, space and punctuation that
/// means nothing in a C, Rust, TOML or Python comment, in a docstring or in Markdown.
/// Left out on purpose: `*` `/` (comment delimiters), `\` and `?` (line splices, trigraphs),
/// `"` (docstring and string ends), `` ` `` `[` `]` `<` `>` `&` `|` `#` (Markdown code,
/// links, HTML, tables, headings), `{` `}` (format strings) and every control character.
fn plain(c: char) -> bool {
    c.is_ascii_alphanumeric()
        || matches!(
            c,
            ' ' | '-'
                | '_'
                | '.'
                | ','
                | ':'
                | ';'
                | '('
                | ')'
                | '+'
                | '='
                | '\''
                | '!'
                | '@'
                | '%'
                | '^'
                | '~'
                | '$'
        )
}

/// `text` as one line of comment or documentation text, inert in every target: characters
/// outside a short list of printable ASCII become `(U+XXXX)` (the mathematical symbols urdyn
/// itself writes — `−`, `θ`, `φ`, `ω`, `²`, `·`, `×` — are spelled out, and a `/` between
/// two letters or digits, as in `m/s`, is kept), and text beyond
/// [`MAX_COMMENT`] characters is replaced by a count.
///
/// The result contains no comment delimiter, no backslash, no `?`, no line end of any kind
/// and nothing Markdown or rustdoc would read as code, a link or HTML.
pub fn comment(text: &str) -> String {
    let mut out = String::with_capacity(text.len().min(4 * MAX_COMMENT));
    let mut kept = 0;
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if kept == MAX_COMMENT {
            let rest = text.chars().count() - kept;
            let _ = write!(out, " ... ({rest} more characters)");
            break;
        }
        kept += 1;
        match c {
            '−' => out.push('-'),
            'θ' => out += "theta",
            'φ' => out += "phi",
            'ω' => out += "w",
            '²' => out += "^2",
            '·' | '×' => out.push(' '),
            c if plain(c) => out.push(c),
            // A `/` between two letters or digits (`m/s`) cannot touch another `/` or a `*`.
            '/' if out.ends_with(|p: char| p.is_ascii_alphanumeric())
                && chars.peek().is_some_and(|n| n.is_ascii_alphanumeric()) =>
            {
                out.push('/')
            }
            c => {
                let _ = write!(out, "(U+{:04X})", c as u32);
            }
        }
    }
    out
}

/// Words that cannot be a C or Rust identifier, a crate's name or a file's stem.
const RESERVED: &[&str] = &[
    // C99 and C11 keywords.
    "auto",
    "break",
    "case",
    "char",
    "const",
    "continue",
    "default",
    "do",
    "double",
    "else",
    "enum",
    "extern",
    "float",
    "for",
    "goto",
    "if",
    "inline",
    "int",
    "long",
    "register",
    "restrict",
    "return",
    "short",
    "signed",
    "sizeof",
    "static",
    "struct",
    "switch",
    "typedef",
    "union",
    "unsigned",
    "void",
    "volatile",
    "while",
    "bool",
    "true",
    "false",
    // Rust keywords, strict and reserved, and names cargo refuses or the prelude holds.
    "as",
    "async",
    "await",
    "crate",
    "dyn",
    "fn",
    "impl",
    "in",
    "let",
    "loop",
    "match",
    "mod",
    "move",
    "mut",
    "pub",
    "ref",
    "self",
    "super",
    "trait",
    "type",
    "unsafe",
    "use",
    "where",
    "abstract",
    "become",
    "box",
    "final",
    "gen",
    "macro",
    "override",
    "priv",
    "try",
    "typeof",
    "unsized",
    "virtual",
    "yield",
    "test",
    "std",
    "core",
    "alloc",
    "proc_macro",
    "build",
    "deps",
    "examples",
    "incremental", // cargo's target folders
    // Device names no Windows file may take.
    "con",
    "prn",
    "aux",
    "nul",
    "com1",
    "com2",
    "com3",
    "com4",
    "com5",
    "com6",
    "com7",
    "com8",
    "com9",
    "lpt1",
    "lpt2",
    "lpt3",
    "lpt4",
    "lpt5",
    "lpt6",
    "lpt7",
    "lpt8",
    "lpt9",
];

/// A 32-bit FNV-1a hash, to keep shortened identifiers apart.
fn fnv1a(text: &str) -> u32 {
    text.bytes().fold(0x811c_9dc5, |h, b| {
        (h ^ u32::from(b)).wrapping_mul(0x0100_0193)
    })
}

/// A C and Rust identifier from `name`, also usable as a file name and (see
/// [`cargo_package`]) a crate name: ASCII letters lowered, every other character `_`, runs
/// of `_` folded into one and none at either end (no reserved `__`/`_X` names), `r` before
/// a leading digit, `robot` for nothing left; longer than [`MAX_IDENTIFIER`], it is cut and
/// ends in 8 hexadecimal digits of a hash of the whole name (so long names stay apart).
/// A reserved word (a keyword of C or Rust, a name cargo or Windows refuses) gets `_robot`.
pub fn identifier(name: &str) -> String {
    let mut s = String::with_capacity(name.len().min(MAX_IDENTIFIER));
    for c in name.chars() {
        let c = if c.is_ascii_alphanumeric() {
            c.to_ascii_lowercase()
        } else {
            '_'
        };
        if c == '_' && (s.is_empty() || s.ends_with('_')) {
            continue;
        }
        s.push(c);
        if s.len() > 4 * MAX_IDENTIFIER {
            break;
        }
    }
    while s.ends_with('_') {
        s.pop();
    }
    if s.is_empty() {
        s.push_str("robot");
    } else if s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, 'r');
    }
    if s.len() > MAX_IDENTIFIER {
        s.truncate(MAX_IDENTIFIER - 9);
        while s.ends_with('_') {
            s.pop();
        }
        let _ = write!(s, "_{:08x}", fnv1a(name));
    }
    if RESERVED.contains(&s.as_str()) {
        s.push_str("_robot");
    }
    s
}

/// A package name cargo accepts, from `name`: [`identifier`] with `-` for `_`.
pub fn cargo_package(name: &str) -> String {
    identifier(name).replace('_', "-")
}

/// `text` in double quotes: printable ASCII as it is, `"` and `\` escaped by a backslash,
/// every other character written by `escape`.
fn quoted(text: &str, escape: impl Fn(&mut String, u32)) -> String {
    let mut s = String::with_capacity(text.len() + 2);
    s.push('"');
    for c in text.chars() {
        match c {
            '"' => s.push_str("\\\""),
            '\\' => s.push_str("\\\\"),
            ' '..='~' => s.push(c),
            c => escape(&mut s, c as u32),
        }
    }
    s.push('"');
    s
}

/// A Rust string literal (with its quotes) denoting exactly `text`: printable ASCII as it
/// is, `"` and `\` escaped, every other character as `\u{…}` (so no bidirectional control,
/// line end or invisible character stands in the source).
pub fn rust_string(text: &str) -> String {
    quoted(text, |s, c| {
        let _ = write!(s, "\\u{{{c:x}}}");
    })
}

/// A TOML basic string (with its quotes) denoting exactly `text`: printable ASCII as it is,
/// `"` and `\` escaped, every other character as `\uXXXX` or `\UXXXXXXXX`.
pub fn toml_string(text: &str) -> String {
    quoted(text, |s, c| {
        let _ = if c <= 0xffff {
            write!(s, "\\u{c:04X}")
        } else {
            write!(s, "\\U{c:08X}")
        };
    })
}

/// Whether `name` can be written in `#include "name"` as it is: 1 to 200 characters of
/// `[A-Za-z0-9._+-]`, not starting with `.` or `-`. `Err` holds the first character that
/// cannot (or `None` for an empty or too long name or a bad first character).
pub fn c_include_name(name: &str) -> Result<(), Option<char>> {
    if name.is_empty() || name.chars().count() > 200 || name.starts_with(['.', '-']) {
        return Err(None);
    }
    match name
        .chars()
        .find(|&c| !(c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '+' | '-')))
    {
        Some(c) => Err(Some(c)),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Undoes [`rust_string`] as rustc reads a literal (the escapes it writes).
    fn unescape_rust(lit: &str) -> String {
        let inner = &lit[1..lit.len() - 1];
        let mut out = String::new();
        let mut it = inner.chars();
        while let Some(c) = it.next() {
            if c != '\\' {
                out.push(c);
                continue;
            }
            match it.next().unwrap() {
                '"' => out.push('"'),
                '\\' => out.push('\\'),
                'u' => {
                    assert_eq!(it.next(), Some('{'));
                    let hex: String = it.by_ref().take_while(|&c| c != '}').collect();
                    out.push(char::from_u32(u32::from_str_radix(&hex, 16).unwrap()).unwrap());
                }
                e => panic!("unexpected escape {e}"),
            }
        }
        out
    }

    proptest! {
        #[test]
        fn comments_hold_only_inert_characters(text in any::<String>()) {
            let c = comment(&text);
            prop_assert!(c.chars().all(|c| plain(c) || c == '/'), "{c:?}");
            prop_assert!(!c.starts_with('/') && !c.ends_with('/'));
            for bad in ["*/", "/*", "//", "\\", "?", "`", "\n", "\r", "\"", "<", "[", "#"] {
                prop_assert!(!c.contains(bad), "{bad:?} in {c:?}");
            }
        }

        #[test]
        fn identifiers_are_identifiers(text in any::<String>()) {
            let s = identifier(&text);
            prop_assert!(!s.is_empty() && s.len() <= MAX_IDENTIFIER + 6);
            prop_assert!(s.starts_with(|c: char| c.is_ascii_lowercase()));
            prop_assert!(s.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_'));
            prop_assert!(!s.contains("__") && !s.ends_with('_'));
            prop_assert!(!RESERVED.contains(&s.as_str()));
        }

        #[test]
        fn rust_strings_denote_the_text(text in any::<String>()) {
            let lit = rust_string(&text);
            prop_assert!(lit.chars().all(|c| (' '..='~').contains(&c)));
            prop_assert_eq!(unescape_rust(&lit), text);
        }

        #[test]
        fn toml_strings_are_printable_ascii(text in any::<String>()) {
            let lit = toml_string(&text);
            prop_assert!(lit.chars().all(|c| (' '..='~').contains(&c)));
            prop_assert!(!lit[1..lit.len() - 1].replace("\\\"", "").contains('"'));
        }
    }

    #[test]
    fn long_names_are_cut_and_kept_apart() {
        let a = identifier(&"a".repeat(100_000));
        let b = identifier(&format!("{}b", "a".repeat(99_999)));
        assert!(
            a.len() <= MAX_IDENTIFIER && b.len() <= MAX_IDENTIFIER,
            "{a} {b}"
        );
        assert_ne!(a, b);
        assert_eq!(identifier("Panda Arm-2"), "panda_arm_2");
        assert_eq!(identifier("2r"), "r2r");
        assert_eq!(identifier("----"), "robot");
        assert_eq!(identifier("fn"), "fn_robot");
        assert_eq!(cargo_package("ür__5"), "r-5");
        let c = comment(&"x".repeat(100_000));
        assert!(
            c.len() < 300 && c.ends_with("(99800 more characters)"),
            "{c}"
        );
        assert_eq!(
            comment("a*/b??/\r#include"),
            "a(U+002A)(U+002F)b(U+003F)(U+003F)(U+002F)(U+000D)(U+0023)include"
        );
        assert_eq!(
            comment("(m/s²) a//b /c d/"),
            "(m/s^2) a(U+002F)(U+002F)b (U+002F)c d(U+002F)"
        );
        assert_eq!(c_include_name("my\"robot.h"), Err(Some('"')));
        assert_eq!(c_include_name("panda_arm-2.h"), Ok(()));
    }
}
