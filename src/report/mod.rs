//! Rendering results for people: console tables now, the verification report later.

pub mod console;
