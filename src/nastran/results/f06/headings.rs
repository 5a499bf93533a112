//! What the f06 reader does with a line outside a table's rows: the dispatch from heading to
//! table, as one ordered table of small recognisers. The first that takes the line wins, so
//! the order is part of the grammar (end of job and messages before headings; MYSTRAN's
//! `OUTPUT FOR EIGENVECTOR` before its block headings; the lines above a heading last).

use super::super::complex::{Form, complex_eigenvalue};
use super::super::eigen::{
    EIGENVALUE_HEADING, eigenvector_heading, mystran_output_for, spaced_heading,
};
use super::super::forces;
use super::super::messages;
use super::super::needle::Needle;
use super::super::number::{integer_after, value_after};
use super::super::table::vector_heading;
use super::super::transient;
use super::super::xy::{SUMMARY_HEADING, Summary, data_heading, push_curve};
use super::super::{Curve, CurvePoints, Eigenvector, PointTable};
use super::{ComplexTable, Reader, Table};

static END_OF_JOB: Needle = Needle::new("* * * END OF JOB * * *");
static JOB_TERMINATED: Needle = Needle::new("JOB TERMINATED");
static GPWG_HEADING: Needle = Needle::new("W E I G H T   G E N E R A T O R");
static SUBCASE: Needle = Needle::new("SUBCASE ");
static SUPERELEMENT: Needle = Needle::new("SUPERELEMENT ");
static COMPONENT: Needle = Needle::new("COMPONENT ");
static MYSTRAN_SUBCASE: Needle = Needle::new("OUTPUT FOR SUBCASE");

/// A recogniser: takes the line (carriage control, body) and returns true, or leaves it.
type Recogniser = fn(&mut Reader, u8, &str) -> bool;

/// Every line outside a table's rows is offered to these in turn.
const RECOGNISERS: [Recogniser; 16] = [
    Reader::end_of_job_line,
    Reader::job_terminated_line,
    Reader::message_line,
    Reader::eigenvalue_heading,
    Reader::mystran_output_for,
    Reader::mystran_block_heading,
    Reader::mystran_output_for_subcase,
    Reader::real_eigenvector_heading,
    Reader::transient_heading,
    Reader::vector_heading,
    Reader::force_heading,
    Reader::mystran_force_heading,
    Reader::gpwg_heading,
    Reader::xy_summary_heading,
    Reader::xy_data_heading,
    Reader::line_above_heading,
];

/// MSC, NX, Simcenter and NASTRAN-95 close with `* * * END OF JOB * * *`, MYSTRAN with
/// `>> MYSTRAN END`; without it the file was cut short.
pub(super) fn is_end_of_job(body: &str) -> bool {
    END_OF_JOB.is_in(body) || body.trim_start().starts_with(">> MYSTRAN END")
}

impl Reader {
    /// Headings, messages and the lines above headings.
    pub(super) fn outside_rows(&mut self, cc: u8, body: &str) {
        for recognise in RECOGNISERS {
            if recognise(self, cc, body) {
                return;
            }
        }
    }

    fn end_of_job_line(&mut self, _: u8, body: &str) -> bool {
        let end = is_end_of_job(body);
        self.end_of_job |= end;
        end
    }

    fn job_terminated_line(&mut self, _: u8, body: &str) -> bool {
        let terminated = JOB_TERMINATED.is_in(body);
        if terminated {
            self.terminated
                .get_or_insert_with(|| body.trim().to_string());
        }
        terminated
    }

    fn message_line(&mut self, cc: u8, body: &str) -> bool {
        let Some((message, text_below)) = messages::message(cc, body) else {
            return false;
        };
        self.results.messages.push(message);
        if text_below {
            self.message_text_below = Some(self.results.messages.len() - 1);
        }
        true
    }

    fn eigenvalue_heading(&mut self, _: u8, body: &str) -> bool {
        let heading = EIGENVALUE_HEADING.is_in(body);
        if heading {
            self.start_table(Table::Eigenvalues);
        }
        heading
    }

    fn mystran_output_for(&mut self, _: u8, body: &str) -> bool {
        let Some(mode) = mystran_output_for(body) else {
            return false;
        };
        self.end_table();
        self.mystran_layout = true;
        self.mystran_mode_above = Some(mode);
        true
    }

    /// The spaced heading of a block under MYSTRAN's `OUTPUT FOR EIGENVECTOR n`.
    fn mystran_block_heading(&mut self, _: u8, body: &str) -> bool {
        let Some(mode) = self.mystran_mode_above else {
            return false;
        };
        let Some(block) = spaced_heading(body) else {
            return false;
        };
        self.mystran_mode_above = None;
        if block == "EIGENVECTOR" {
            self.start_eigenvector(mode, None, false);
        } else {
            *self.mystran_blocks_skipped.entry(block).or_default() += 1;
        }
        true
    }

    /// MYSTRAN's `OUTPUT FOR SUBCASE n` above a static run's blocks.
    fn mystran_output_for_subcase(&mut self, _: u8, body: &str) -> bool {
        let Some(subcase) = MYSTRAN_SUBCASE
            .is_in(body)
            .then(|| integer_after(body, MYSTRAN_SUBCASE.text))
            .flatten()
        else {
            return false;
        };
        self.end_table();
        self.mystran_layout = true;
        self.subcase = Some(subcase);
        true
    }

    /// MSC's and NASTRAN-95's spring force headings.
    fn force_heading(&mut self, _: u8, body: &str) -> bool {
        let Some(element_type) = forces::heading(body) else {
            return false;
        };
        let index = self
            .results
            .element_forces_index(element_type, self.subcase);
        self.start_table(Table::ElementForces(index));
        true
    }

    /// MYSTRAN's `E L E M E N T   E N G I N E E R I N G   F O R C E S` and the type line under it.
    fn mystran_force_heading(&mut self, _: u8, body: &str) -> bool {
        if forces::is_mystran_forces_heading(body) {
            self.end_table();
            self.mystran_forces_above = true;
            return true;
        }
        if !std::mem::take(&mut self.mystran_forces_above) {
            return false;
        }
        if let Some(element_type) = forces::mystran_type(body) {
            let index = self
                .results
                .element_forces_index(element_type, self.subcase);
            self.start_table(Table::ElementForces(index));
        }
        true
    }

    fn real_eigenvector_heading(&mut self, _: u8, body: &str) -> bool {
        let Some(heading) = eigenvector_heading(body) else {
            return false;
        };
        self.start_eigenvector(heading.mode, heading.cycles, true);
        true
    }

    /// A real displacement, velocity or acceleration heading under `POINT-ID =`: SORT2
    /// transient output, one table per quantity (`transient.rs`).
    fn transient_heading(&mut self, _: u8, body: &str) -> bool {
        let Some(point) = self.point_above else {
            return false;
        };
        let Some(quantity) = transient::heading(body) else {
            return false;
        };
        self.point_above = None;
        let cursor = transient::open(&mut self.results.transient, quantity, self.subcase, point);
        self.start_table(Table::Transient(cursor));
        true
    }

    /// Real and complex displacement, velocity and acceleration, and complex eigenvectors.
    fn vector_heading(&mut self, _: u8, body: &str) -> bool {
        let Some((quantity, complex)) = vector_heading(body) else {
            return false;
        };
        if complex {
            let sort2_point = self.point_above.take();
            let table = ComplexTable {
                quantity,
                form: Form::RealImaginary,
                point: sort2_point,
                frequency_hz: if sort2_point.is_some() {
                    None
                } else {
                    self.frequency_above.take()
                },
                mode: (quantity == "EIGENVECTOR")
                    .then(|| integer_after(body, "NO."))
                    .flatten(),
                eigenvalue: self.complex_eigenvalue_above.take(),
                first: None,
            };
            self.start_table(Table::Complex(table));
        } else {
            let index = self.results.real_vectors_index(quantity, self.subcase);
            self.start_table(Table::RealVectors(index));
        }
        true
    }

    fn gpwg_heading(&mut self, _: u8, body: &str) -> bool {
        if !GPWG_HEADING.is_in(body) {
            return false;
        }
        self.gpwg_count += 1;
        // Only the first (the whole model); later ones are per superelement or repeats.
        if self.gpwg_count == 1 {
            self.start_table(Table::Gpwg(Box::default()));
        }
        true
    }

    fn xy_summary_heading(&mut self, _: u8, body: &str) -> bool {
        let heading = SUMMARY_HEADING.is_in(body);
        if heading {
            self.start_table(Table::XySummary(Summary::default()));
        }
        heading
    }

    fn xy_data_heading(&mut self, _: u8, body: &str) -> bool {
        let Some((quantity, grid, component)) = data_heading(body) else {
            return false;
        };
        let same =
            self.results.curves.last().is_some_and(|c| {
                c.quantity == quantity && c.grid == grid && c.component == component
            });
        if !same {
            let curve = Curve {
                kind: "XY".into(),
                quantity,
                grid,
                component,
                rms: None,
                zero_crossings_hz: None,
                points: CurvePoints::default(),
            };
            push_curve(&mut self.results.curves, curve);
        }
        let index = self.results.curves.len() - 1;
        self.start_table(Table::XyData(index));
        true
    }

    /// Values printed above a table heading, kept for the heading that follows.
    fn line_above_heading(&mut self, _: u8, body: &str) -> bool {
        let text = body.trim_start();
        if let Some(value) = complex_eigenvalue(text) {
            self.complex_eigenvalue_above = Some(value);
        } else if text.starts_with("EIGENVALUE =") {
            self.eigenvalue_above = value_after(text, "EIGENVALUE =");
            self.frequency_above = value_after(text, "CYCLIC FREQUENCY =");
        } else if let Some(point) = text
            .starts_with("POINT-ID")
            .then(|| integer_after(text, "POINT-ID ="))
            .flatten()
        {
            self.point_above = Some(point);
        } else if text.starts_with("FREQUENCY =") {
            self.frequency_above = value_after(text, "FREQUENCY =");
        } else if let Some(subcase) = title_right(body, &SUBCASE).and_then(|n| n.parse().ok()) {
            self.subcase = Some(subcase);
        } else if let Some(id) = title_right(body, &SUPERELEMENT).and_then(|n| n.parse().ok()) {
            self.superelement = Some(id);
        } else if let Some(part) = title_right(body, &COMPONENT) {
            self.part = Some(part.to_string());
        }
        true
    }

    /// An eigenvector table of `mode`; `cycles` from its heading. Where `may_continue` (paged
    /// output), the same mode, subcase and part as the last vector continue it past a page break.
    fn start_eigenvector(&mut self, mode: u32, cycles: Option<f64>, may_continue: bool) {
        let frequency_hz = cycles.or(self.frequency_above.take());
        let eigenvalue = self.eigenvalue_above.take();
        let same = may_continue
            && self.results.eigenvectors.last().is_some_and(|v| {
                v.mode == mode && v.subcase == self.subcase && v.part == self.part
            });
        if !same {
            self.results.eigenvectors.push(Eigenvector {
                mode,
                frequency_hz,
                eigenvalue,
                subcase: self.subcase,
                part: self.part.clone(),
                points: PointTable::default(),
            });
        }
        let index = self.results.eigenvectors.len() - 1;
        self.start_table(Table::Eigenvector(index, same));
    }
}

/// The word after `key` (`SUBCASE 3`, `COMPONENT DHUB`) at the right of the title line under a
/// page header — not in the case control echo, where the line starts with its command count.
fn title_right<'a>(body: &'a str, key: &Needle) -> Option<&'a str> {
    // The forward search is vectorised, the backward one is not: most lines hold no key at all.
    if !key.is_in(body) {
        return None;
    }
    let (before, after) = key.rsplit_once(body.trim_end())?;
    let word = after.trim();
    let one_word = !word.is_empty() && !word.contains(' ');
    (before.ends_with(' ') && before.len() > 60 && one_word).then_some(word)
}
