//! Names as they are shown to a person.

use std::borrow::Cow;

/// `text` made safe to print as (part of) one terminal line: line breaks, other control
/// characters (C0 and C1, e.g. the 8-bit CSI U+009B) and the bidirectional overrides that
/// reorder a terminal line are written as escapes (`\n`, `\r`, `\u{202e}`), so a name in a
/// URDF cannot forge output lines or hide text. Text without them is returned as it is.
pub fn one_line(text: &str) -> Cow<'_, str> {
    let unsafe_char = |c: char| {
        c.is_control()
            || matches!(c, '\u{200e}' | '\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}')
    };
    if !text.chars().any(unsafe_char) {
        return Cow::Borrowed(text);
    }
    let mut s = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        match c {
            '\n' => s.push_str("\\n"),
            '\r' => s.push_str("\\r"),
            '\t' => s.push_str("\\t"),
            c if unsafe_char(c) => s.push_str(&format!("\\u{{{:x}}}", c as u32)),
            c => s.push(c),
        }
    }
    Cow::Owned(s)
}
