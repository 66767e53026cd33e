#pragma once

#include <string>
#include <vector>

// The results database's tables, as SQL built from the one declaration of the parameters
// (model::ParamFields) and outputs (model::SampleFields). Used by ResultsStore only.
//
//   sweeps(id, name, spec, state, ..., owner, request, refused_samples)   one per sweep
//   cells(id, cell_key UNIQUE, <per-cell parameters>)     the parameters of a theta0 line, once
//   blocks(id, sweep_id, job, begin, rows, points, failed, provenance, model_version,
//          created_at, runs, samples)                      one per result batch: its samples
//                                                          packed column by column (sample_block.h)
//   block_cells(cell, block, first, rows)                 which cells each block holds
//   links(sweep_id, idx, block, row, cell, failed)        points answered by another sweep's block
//   provenance, searches, quarantine, meta
// A sweep's point idx is answered by exactly one row: of a block of that sweep (idx = begin +
// offset) or by a link. The sample_rows virtual table (sample_rows_table.h) reads them back as one
// SQL row per point.

namespace hopsweep::store::schema {

// 3: samples stored per result batch, packed; links instead of per-point keys.
inline constexpr int kVersion = 3;

// The statements that create every table and index (IF NOT EXISTS), in order.
std::vector<std::string> CreateTables();

// Columns added to `table` since its version-3 form, as "NAME TYPE DEFAULT ...": files written
// before them lack them (the writer adds them when it opens such a file).
std::vector<std::string> AddedColumns(const std::string& table);

// Query column names, in order: idx, parameters, status, message, outputs, provenance.
std::vector<std::string> QueryColumns();

}  // namespace hopsweep::store::schema
