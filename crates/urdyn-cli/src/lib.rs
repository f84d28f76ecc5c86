//! The `urdyn` command-line tool as a library: one module per subcommand, plus the shared
//! pieces (loading, state parsing, output files, formatting). The binary (`main.rs`) only
//! dispatches; the fuzz targets (`fuzz/`) call the input parsers directly.

#[macro_use]
pub mod format;
pub mod batch;
pub mod bench;
pub mod check;
pub mod closed_form;
pub mod codegen;
pub mod constraints;
pub mod draw;
pub mod dynamics;
pub mod error;
pub mod eval;
pub mod eval_lanes;
pub mod inspect;
pub mod load;
pub mod output;
pub mod simulate;
pub mod simulate_contacts;
pub mod state;
pub mod view;
