#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <system_error>

#include "client/cli/command_error.h"
#include "client/commands/stored_sweep.h"
#include "client/cli/command_list.h"
#include "client/netcdf/netcdf_export.h"
#include "core/model/validation_error.h"
#include "core/store/results_store.h"
#include "core/store/where_filter.h"

// hopsweep export ID --db DB [--where W] [--format csv|jsonl|netcdf] [--out FILE]: every stored
// point of a sweep (or those the filter keeps) for a researcher's own tools. Unlike `query`, it
// writes as it reads, so memory stays flat however large the sweep, and every number is
// printed exactly (the shortest text that reads back to the same double), so a value
// re-read from the export equals the stored one bit for bit. netcdf writes the whole grid as a
// CF NetCDF-4 file for xarray (client/netcdf/netcdf_export.h): a file, so --out is required,
// and the grid is whole, so --where is not taken (select in xarray instead).

namespace hopsweep::client {
namespace {

enum class ExportFormat { kCsv, kJsonLines, kNetcdf };

struct ExportCommand {
  std::string sweep_id;
  std::string db;
  std::string where;
  std::string format = "csv";
  std::string out;  // empty: standard output
};

ExportFormat ParseExportFormat(const std::string& name) {
  if (name == "csv") return ExportFormat::kCsv;
  if (name == "jsonl") return ExportFormat::kJsonLines;
  if (name == "netcdf") return ExportFormat::kNetcdf;
  throw model::ValidationError("format", name, "one of csv|jsonl|netcdf");
}

std::string ExactNumber(double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

// Whole numbers (idx, flags) as integers, the rest as doubles: both read back exactly.
nlohmann::ordered_json JsonNumber(double v) {
  constexpr double kExactIntegers = 9007199254740992.0;  // 2^53
  if (std::isfinite(v) && v == std::trunc(v) && std::fabs(v) < kExactIntegers) return static_cast<std::int64_t>(v);
  return v;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void WriteRows(store::ResultsStore& store, const ExportCommand& c, ExportFormat format, std::ostream& out) {
  const std::vector<std::string> columns = store::ResultsStore::QueryColumns();
  const store::SqlFilter filter = store::CompileFilter(c.where, columns);
  if (format == ExportFormat::kCsv) {
    for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
    out << "\n";
  }
  std::string line;
  store.Query(c.sweep_id, filter, [&](const std::vector<store::ResultsStore::Cell>& cells) {
    line.clear();
    if (format == ExportFormat::kCsv) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i) line += ',';
        if (!cells[i]) continue;  // NULL: an empty field
        if (const double* d = std::get_if<double>(&*cells[i])) line += ExactNumber(*d);
        else line += CsvField(std::get<std::string>(*cells[i]));
      }
    } else {
      // nlohmann prints doubles as the shortest round-trip text too.
      nlohmann::ordered_json object = nlohmann::ordered_json::object();
      for (std::size_t i = 0; i < cells.size() && i < columns.size(); ++i) {
        if (!cells[i]) object[columns[i]] = nullptr;
        else if (const double* d = std::get_if<double>(&*cells[i])) object[columns[i]] = JsonNumber(*d);
        else object[columns[i]] = std::get<std::string>(*cells[i]);
      }
      line = object.dump();
    }
    line += '\n';
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
  });
}

int RunExport(const ExportCommand& c, std::ostream& out) {
  const ExportFormat format = ParseExportFormat(c.format);
  RequireDatabase(c.db, "export");
  store::ResultsStore store(c.db, store::ResultsStore::Access::kRead);
  RequireSweep(store, c.db, c.sweep_id);
  store::CompileFilter(c.where, store::ResultsStore::QueryColumns());  // a bad filter writes nothing
  if (format == ExportFormat::kNetcdf) {
    if (c.out.empty()) throw model::ValidationError("out", "(none)", "a file to write: --format netcdf writes a file");
    if (!c.where.empty()) {
      throw model::ValidationError("where", c.where, "no filter with --format netcdf (the file is the whole grid: select in xarray)");
    }
    const netcdf::ExportSummary s = netcdf::ExportNetcdf(store, *store.Sweep(c.sweep_id), c.out);
    out << c.out << ": " << s.points << " grid points, " << s.stored << " stored (the others are fill values)\n";
    return 0;
  }
  if (c.out.empty()) {
    WriteRows(store, c, format, out);
    out.flush();
    return 0;
  }
  // To a file: written beside it and renamed once complete, so a failure leaves no partial file.
  const std::string partial = c.out + ".partial";
  {
    std::ofstream file(partial, std::ios::binary | std::ios::trunc);
    if (!file) throw CommandError("cannot write " + partial);
    try {
      WriteRows(store, c, format, file);
      file.flush();
      if (!file) throw CommandError("cannot write " + partial + " (disk full?)");
    } catch (...) {
      file.close();
      std::remove(partial.c_str());
      throw;
    }
  }
  std::error_code ec;
  std::filesystem::rename(partial, c.out, ec);
  if (ec) {
    std::remove(partial.c_str());
    throw CommandError("cannot rename " + partial + " to " + c.out + ": " + ec.message());
  }
  return 0;
}

}  // namespace

Registered AddExport(CLI::App& sub) {
  auto c = std::make_shared<ExportCommand>();
  AddStoredSweepOptions(sub, c->sweep_id, c->db);
  sub.add_option("--where", c->where, "filter, as for query, e.g. \"m = 10 and h = 0.57\"");
  sub.add_option("--format", c->format, "csv | jsonl | netcdf (default csv; netcdf: a CF NetCDF-4 file for xarray, needs --out)");
  sub.add_option("--out", c->out, "write to this file (complete or not at all) instead of standard output");
  Registered registered = Bind(c, RunExport);
  registered.streams = true;  // rows go out as they are read, never all in memory
  return registered;
}

}  // namespace hopsweep::client
