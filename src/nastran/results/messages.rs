//! Solver messages.
//!
//! - MSC/NX/Simcenter: ` *** USER WARNING MESSAGE 324 (XSORSO)` with the text on the next line;
//!   `^^^ USER   WARNING MESSAGE 9247 (AUTOSUP)`; `*** USER INFORMATION MESSAGE - SINGULARITIES …`.
//! - NASTRAN-95: `0*** USER FATAL MESSAGE 3019, …` and, inside boxes, `+ NASTRAN INFORMATION MESSAGE 3307, …`;
//!   its DMAP compiler's ` *** USER POTENTIALLY FATAL MESSAGE  22,` does not stop a run by itself.
//! - MYSTRAN: ` *INFORMATION: AUTOSPC …`, ` *WARNING    : …`, ` *ERROR   1234: …` (errors stop the run).

use super::{Message, Severity};

/// The message that starts on this line, and whether its text is on the next line.
pub fn message(cc: u8, body: &str) -> Option<(Message, bool)> {
    let text = body.trim();
    if let Some(rest) = text
        .strip_prefix('*')
        .filter(|r| r.starts_with(|c: char| c.is_ascii_alphabetic()))
    {
        return mystran(rest);
    }
    let marked = text.starts_with("***") || text.starts_with("^^^");
    if !marked && cc != b'+' {
        return None;
    }
    let words: Vec<&str> = text.split_whitespace().collect();
    let at = words.iter().position(|w| *w == "MESSAGE")?;
    let (severity, severity_words) = match *words.get(at.checked_sub(1)?)? {
        "FATAL" if at >= 2 && words[at - 2] == "POTENTIALLY" => (Severity::PotentiallyFatal, 2),
        "FATAL" => (Severity::Fatal, 1),
        "WARNING" => (Severity::Warning, 1),
        "INFORMATION" => (Severity::Information, 1),
        _ => return None,
    };
    let origin = at
        .checked_sub(severity_words + 1)
        .and_then(|i| words.get(i))
        .filter(|w| w.chars().all(|c| c.is_ascii_uppercase()))
        .map(|w| w.to_string());
    if !marked && origin.as_deref() != Some("NASTRAN") {
        return None;
    }
    let mut rest = &words[at + 1..];
    let number = rest
        .first()
        .and_then(|w| w.trim_end_matches(',').parse::<u32>().ok());
    if number.is_some() {
        rest = &rest[1..];
    }
    let mut module = None;
    if rest.first().is_some_and(|w| w.starts_with('(')) {
        let end = rest.iter().position(|w| w.ends_with(')')).unwrap_or(0);
        let name = rest[..=end].join(" ");
        module = Some(
            name.trim_matches(|c| c == '(' || c == ')' || c == ' ')
                .to_string(),
        );
        rest = &rest[end + 1..];
    }
    let text = rest
        .join(" ")
        .trim_start_matches([',', '-', ' '])
        .trim_end_matches(['*', ' '])
        .to_string();
    let needs_text = text.is_empty();
    Some((
        Message {
            severity,
            number,
            origin,
            module,
            text,
        },
        needs_text,
    ))
}

/// `INFORMATION: text`, `WARNING    : text`, `ERROR   1234: text` (after the leading `*`).
fn mystran(rest: &str) -> Option<(Message, bool)> {
    let word_end = rest
        .find(|c: char| !c.is_ascii_alphabetic())
        .unwrap_or(rest.len());
    let severity = match &rest[..word_end] {
        "ERROR" | "FATAL" => Severity::Fatal,
        "WARNING" => Severity::Warning,
        "INFORMATION" => Severity::Information,
        _ => return None,
    };
    let after = &rest[word_end..];
    let colon = after.find(':')?;
    let number = after[..colon].trim().parse::<u32>().ok();
    let text = after[colon + 1..].trim().to_string();
    let needs_text = text.is_empty();
    Some((
        Message {
            severity,
            number,
            origin: None,
            module: None,
            text,
        },
        needs_text,
    ))
}

/// The text of a message continued on the next line (`^^^ F1 ON THE EIGR …`).
pub fn continuation(body: &str) -> Option<String> {
    let text = body.trim().trim_start_matches(['^', '*', ' ']).trim();
    (!text.is_empty()).then(|| text.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn msc_message_with_module_and_text_below() {
        let Some((m, needs_text)) = message(b' ', "*** USER WARNING MESSAGE 324 (XSORSO)") else {
            panic!("not read");
        };
        assert_eq!(
            (m.severity, m.number, m.module.as_deref()),
            (Severity::Warning, Some(324), Some("XSORSO"))
        );
        assert!(needs_text);
        let Some((m, _)) = message(b' ', "^^^ USER INFORMATION MESSAGE 9035 (RESLOAD )    ") else {
            panic!("not read");
        };
        assert_eq!(
            (m.number, m.module.as_deref()),
            (Some(9035), Some("RESLOAD"))
        );
    }

    #[test]
    fn nastran95_fatal_with_text_on_the_line() {
        let Some((m, needs_text)) = message(b'0', "*** USER FATAL MESSAGE 3019, MAXLINES EXCEEDED")
        else {
            panic!("not read");
        };
        assert_eq!(m.severity, Severity::Fatal);
        assert_eq!(m.origin.as_deref(), Some("USER"));
        assert_eq!(m.number, Some(3019));
        assert_eq!(m.text, "MAXLINES EXCEEDED");
        assert!(!needs_text);
    }

    #[test]
    fn nastran95_potentially_fatal_is_not_fatal() {
        let Some((m, needs_text)) = message(b' ', "*** USER POTENTIALLY FATAL MESSAGE  22,") else {
            panic!("not read");
        };
        assert_eq!(
            (m.severity, m.number, m.origin.as_deref()),
            (Severity::PotentiallyFatal, Some(22), Some("USER"))
        );
        assert!(needs_text);
        assert_eq!(m.to_string(), "USER POTENTIALLY FATAL MESSAGE 22");
    }

    #[test]
    fn boxed_and_mystran_messages() {
        let boxed = "                                            NASTRAN INFORMATION MESSAGE 3307, POTENTIALLY         *";
        let Some((m, _)) = message(b'+', boxed) else {
            panic!("not read")
        };
        assert_eq!((m.number, m.text.as_str()), (Some(3307), "POTENTIALLY"));
        let Some((m, _)) = message(b' ', "*ERROR  1055: NO EIGENVALUES FOUND") else {
            panic!("not read");
        };
        assert_eq!((m.severity, m.number), (Severity::Fatal, Some(1055)));
        assert!(message(b' ', "DISP(PRINT,PUNCH) = ALL").is_none());
        assert!(message(b' ', "THE WARNING MESSAGE ABOVE").is_none());
    }
}
