//! Table 3: the 146-word header in front of every block of results (SPEC §15).

use super::words::Words;
use crate::nastran::results::Heading;

/// What a results block is, from its table-3 header.
#[derive(Debug, Clone, PartialEq)]
pub struct Table3 {
    /// 1 statics, 2 real modes, 5 frequency, 6 transient, 9 complex modes.
    pub analysis: i64,
    /// 1 displacement, 7 eigenvector, 10 velocity, 11 acceleration; NX random 5xx/6xx/8xx/9xx.
    pub table_code: i64,
    /// The sort code's SORT2 bit (table code / 1000 & 2): NX and MSC may write SORT2 output
    /// under a SORT1 name (OUGV1, OAG1).
    pub sort2: bool,
    /// Word 3: the reference point of OGPWG.
    pub word3: i64,
    pub subcase: i64,
    /// Word 5 as an integer: the mode, or node·10 + device in SORT2.
    pub word5: i64,
    /// Word 5 as a real: the frequency in SORT1 frequency output.
    pub word5_real: f64,
    /// Word 6 as an integer: the component in MSC's PSDF table.
    pub word6: i64,
    /// Word 6 as a real: the eigenvalue (real part of a complex one).
    pub word6_real: f64,
    /// Word 7 as a real: the imaginary part of a complex eigenvalue.
    pub word7_real: f64,
    /// Word 8 as a real: the RMS in MSC's PSDF table.
    pub word8_real: f64,
    /// Older MSC random tables: 1 PSD, 2 autocorrelation, 3 RMS, 4 N0, 5 cumulative RMS.
    pub random_code: i64,
    /// 1 real, 2 real/imaginary, 3 magnitude/phase.
    pub format_code: i64,
    /// Words per row.
    pub num_wide: usize,
}

impl Table3 {
    pub fn read(w: &Words) -> Table3 {
        Table3 {
            analysis: w.int(0) / 10,
            table_code: w.int(1).rem_euclid(1000),
            sort2: w.int(1).div_euclid(1000) & 2 != 0,
            word3: w.int(2),
            subcase: w.int(3),
            word5: w.int(4),
            word5_real: w.real(4),
            word6: w.int(5),
            word6_real: w.real(5),
            word7_real: w.real(6),
            word8_real: w.real(7),
            random_code: w.int(7),
            format_code: w.int(8),
            num_wide: usize::try_from(w.int(9)).unwrap_or(0),
        }
    }

    /// The title, subtitle and label of the table 3 `w`: words 51–82, 83–114 and the first
    /// half of 115–146 (MSC and NX write 128 characters each); `None` when all are blank. Read
    /// only until a table has one: a large table has thousands of blocks.
    pub fn heading(w: &Words) -> Option<Heading> {
        let heading = Heading {
            title: w.text(50, 82),
            subtitle: w.text(82, 114),
            // The label's second half holds the subcase name again (or a p-value step).
            label: w.text(114, 130),
        };
        let blank =
            heading.title.is_empty() && heading.subtitle.is_empty() && heading.label.is_empty();
        (!blank).then_some(heading)
    }

    /// The subcase as the result model holds it.
    pub fn subcase_id(&self) -> Option<u32> {
        u32::try_from(self.subcase).ok().filter(|&s| s > 0)
    }

    /// The quantity of a displacement-family table code (the last two digits, so NX's random
    /// 601/610/611 name their quantity too).
    pub fn quantity(&self) -> Option<&'static str> {
        match self.table_code % 100 {
            1 => Some("DISPLACEMENT"),
            7 => Some("EIGENVECTOR"),
            10 => Some("VELOCITY"),
            11 => Some("ACCELERATION"),
            _ => None,
        }
    }
}

/// A grid id word: node·10 + device code.
#[inline]
pub fn node(word: i64) -> Option<u32> {
    u32::try_from(word / 10).ok().filter(|&n| n > 0)
}

/// Grid types 1 G, 2 S, 3 E, 7 L.
#[inline]
pub fn point_type(word: i64) -> Option<char> {
    match word {
        1 => Some('G'),
        2 => Some('S'),
        3 => Some('E'),
        7 => Some('L'),
        _ => None,
    }
}
