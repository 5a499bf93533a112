//! Fixed texts (table headings, keys) looked for in every line outside a table, each with its
//! memchr searchers built once rather than on every line.

use memchr::memmem::{Finder, FinderRev};
use std::sync::OnceLock;

pub struct Needle {
    pub text: &'static str,
    finders: OnceLock<(Finder<'static>, FinderRev<'static>)>,
}

impl Needle {
    pub const fn new(text: &'static str) -> Needle {
        Needle {
            text,
            finders: OnceLock::new(),
        }
    }

    fn finders(&self) -> &(Finder<'static>, FinderRev<'static>) {
        self.finders
            .get_or_init(|| (Finder::new(self.text), FinderRev::new(self.text)))
    }

    pub fn is_in(&self, line: &str) -> bool {
        self.finders().0.find(line.as_bytes()).is_some()
    }

    /// The text before and after the first occurrence.
    pub fn split_once<'a>(&self, line: &'a str) -> Option<(&'a str, &'a str)> {
        let at = self.finders().0.find(line.as_bytes())?;
        Some((line.get(..at)?, line.get(at + self.text.len()..)?))
    }

    /// The text before and after the last occurrence.
    pub fn rsplit_once<'a>(&self, line: &'a str) -> Option<(&'a str, &'a str)> {
        let at = self.finders().1.rfind(line.as_bytes())?;
        Some((line.get(..at)?, line.get(at + self.text.len()..)?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_and_last_occurrence() {
        static KEY: Needle = Needle::new("ID =");
        assert!(KEY.is_in("CURVE ID = 1"));
        assert_eq!(KEY.split_once("a ID = b ID = c"), Some(("a ", " b ID = c")));
        assert_eq!(
            KEY.rsplit_once("a ID = b ID = c"),
            Some(("a ID = b ", " c"))
        );
        assert_eq!(KEY.split_once("nothing"), None);
    }
}
