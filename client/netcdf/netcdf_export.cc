#include "client/netcdf/netcdf_export.h"

#include <netcdf.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <system_error>
#include <vector>

#include "client/netcdf/grid_layout.h"
#include "core/model/sample_fields.h"
#include "core/spec/sweep_spec.h"

namespace hopsweep::netcdf {
namespace {

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();
constexpr signed char kNoStatus = -1;

// Every NetCDF call's code checked in one place; the message names the file.
class File {
 public:
  explicit File(const std::string& path) : path_(path) {
    Check(nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &id_), "create");
  }
  ~File() {
    if (id_ >= 0) nc_close(id_);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;

  void Check(int code, const char* what) const {
    if (code != NC_NOERR) throw NetcdfError("NetCDF: cannot " + std::string(what) + " " + path_ + ": " + nc_strerror(code));
  }
  void Close() {
    const int id = id_;
    id_ = -1;
    Check(nc_close(id), "close");
  }
  int id() const { return id_; }
  void Text(int var, const char* name, const std::string& value) const {
    Check(nc_put_att_text(id_, var, name, value.size(), value.c_str()), "write an attribute of");
  }

 private:
  std::string path_;
  int id_ = -1;
};

// dim < 0: a scalar coordinate.
int DefineCoordinate(File& f, const Coordinate& c, int dim) {
  int var = -1;
  const int rank = dim < 0 ? 0 : 1;
  if (!c.labels.empty()) {
    f.Check(nc_def_var(f.id(), c.name.c_str(), NC_STRING, rank, &dim, &var), ("define coordinate " + c.name + " in").c_str());
  } else {
    f.Check(nc_def_var(f.id(), c.name.c_str(), NC_DOUBLE, rank, &dim, &var), ("define coordinate " + c.name + " in").c_str());
    f.Check(nc_def_var_fill(f.id(), var, NC_FILL, &kMissing), "set a fill value in");
  }
  if (!c.unit.empty()) f.Text(var, "units", c.unit);
  return var;
}

void WriteCoordinate(File& f, const Coordinate& c, int var) {
  if (!c.labels.empty()) {
    std::vector<const char*> texts;
    for (const std::string& s : c.labels) texts.push_back(s.c_str());
    f.Check(nc_put_var_string(f.id(), var, texts.data()), "write a coordinate of");
  } else {
    f.Check(nc_put_var_double(f.id(), var, c.numbers.data()), "write a coordinate of");
  }
}

std::string StatusMeanings() {
  std::string meanings;
  for (model::SampleStatus s : model::AllSampleStatuses()) meanings += (meanings.empty() ? "" : " ") + std::string(Name(s));
  return meanings;
}

}  // namespace

ExportSummary ExportNetcdf(store::ResultsStore& store, const store::SweepRow& sweep, const std::string& path) {
  const spec::SweepSpec spec = spec::ParseSpec(sweep.spec_text, sweep.name + " (stored)", {});
  const GridLayout layout = LayoutOf(spec);
  const std::string partial = path + ".partial";
  ExportSummary summary;
  summary.points = layout.points;
  try {
    File f(partial);
    std::vector<int> dims;
    std::string auxiliary;  // the coordinates attribute: every coordinate not a dimension's own
    for (const Dimension& d : layout.dimensions) {
      int dim = -1;
      f.Check(nc_def_dim(f.id(), d.name.c_str(), d.size, &dim), "define a dimension in");
      dims.push_back(dim);
    }
    std::vector<std::pair<const Coordinate*, int>> coordinates;
    for (std::size_t i = 0; i < layout.dimensions.size(); ++i) {
      for (const Coordinate& c : layout.dimensions[i].coordinates) {
        coordinates.push_back({&c, DefineCoordinate(f, c, dims[i])});
        if (c.name != layout.dimensions[i].name) auxiliary += (auxiliary.empty() ? "" : " ") + c.name;
      }
    }
    for (const Coordinate& c : layout.scalars) {
      coordinates.push_back({&c, DefineCoordinate(f, c, -1)});
      auxiliary += (auxiliary.empty() ? "" : " ") + c.name;
    }
    // One theta0 line per chunk: the writes below are one chunk each, in order.
    std::vector<std::size_t> chunk(dims.size(), 1);
    if (!chunk.empty()) chunk.back() = layout.line;  // 1 unless theta0 is the last dimension
    const auto fields = model::SampleFields();
    std::vector<int> vars;
    for (const model::SampleField& field : fields) {
      int var = -1;
      f.Check(nc_def_var(f.id(), std::string(field.name).c_str(), NC_DOUBLE, static_cast<int>(dims.size()), dims.data(), &var),
              "define a variable in");
      if (!dims.empty()) f.Check(nc_def_var_chunking(f.id(), var, NC_CHUNKED, chunk.data()), "chunk a variable in");
      f.Check(nc_def_var_fill(f.id(), var, NC_FILL, &kMissing), "set a fill value in");
      f.Text(var, "long_name", std::string(field.label));
      if (!field.unit.empty()) f.Text(var, "units", UdunitsOf(field.unit));
      if (!auxiliary.empty()) f.Text(var, "coordinates", auxiliary);
      vars.push_back(var);
    }
    int status_var = -1;
    f.Check(nc_def_var(f.id(), "status", NC_BYTE, static_cast<int>(dims.size()), dims.data(), &status_var), "define a variable in");
    if (!dims.empty()) f.Check(nc_def_var_chunking(f.id(), status_var, NC_CHUNKED, chunk.data()), "chunk a variable in");
    f.Check(nc_def_var_fill(f.id(), status_var, NC_FILL, &kNoStatus), "set a fill value in");
    std::vector<signed char> flags;
    for (model::SampleStatus s : model::AllSampleStatuses()) flags.push_back(static_cast<signed char>(s));
    f.Check(nc_put_att_schar(f.id(), status_var, "flag_values", NC_BYTE, flags.size(), flags.data()), "write an attribute of");
    f.Text(status_var, "flag_meanings", StatusMeanings());
    f.Text(status_var, "long_name", "outcome of the sample (-1: not stored)");
    if (!auxiliary.empty()) f.Text(status_var, "coordinates", auxiliary);

    f.Text(NC_GLOBAL, "Conventions", "CF-1.8");
    f.Text(NC_GLOBAL, "title", sweep.name);
    f.Text(NC_GLOBAL, "institution", "hopsweep");
    f.Text(NC_GLOBAL, "source", "hopsweep, " + std::string(HOPSWEEP_BUILD_VERSION) + ", model version " +
                                    std::to_string(HOPSWEEP_MODEL_VERSION));
    f.Text(NC_GLOBAL, "hopsweep_sweep_id", sweep.id);
    f.Text(NC_GLOBAL, "hopsweep_sweep_state", std::string(protocol::Name(sweep.state)));
    f.Text(NC_GLOBAL, "hopsweep_owner", sweep.owner);
    f.Text(NC_GLOBAL, "hopsweep_spec", sweep.spec_text);
    f.Check(nc_enddef(f.id()), "finish the header of");
    for (const auto& [c, var] : coordinates) WriteCoordinate(f, *c, var);

    // One line buffered per variable, flushed when the walk leaves it (and the last at the end).
    const std::size_t line = layout.line;
    std::vector<std::vector<double>> values(fields.size(), std::vector<double>(line, kMissing));
    std::vector<signed char> statuses(line, kNoStatus);
    std::uint64_t current = 0;
    bool any = false;
    std::vector<std::size_t> start(dims.size(), 0);
    auto flush = [&] {
      if (!any) return;
      // The line's first point decoded over the swept dimensions (each unswept axis has one
      // value, so it adds nothing to the index).
      std::uint64_t rest = current * line;
      for (std::size_t d = dims.size(); d-- > 0;) {
        start[d] = static_cast<std::size_t>(rest % layout.dimensions[d].size);
        rest /= layout.dimensions[d].size;
      }
      for (std::size_t v = 0; v < vars.size(); ++v) {
        f.Check(nc_put_vara_double(f.id(), vars[v], start.data(), chunk.data(), values[v].data()), "write");
        std::fill(values[v].begin(), values[v].end(), kMissing);
      }
      f.Check(nc_put_vara_schar(f.id(), status_var, start.data(), chunk.data(), statuses.data()), "write");
      std::fill(statuses.begin(), statuses.end(), kNoStatus);
      any = false;
    };
    store.ForEachSample(sweep.id, [&](const store::StoredCell&, const store::StoredSample& s) {
      if (s.role != protocol::SampleRole::kGridPoint || s.idx >= layout.points) return;
      const std::uint64_t cell = s.idx / line;
      if (any && cell != current) flush();
      current = cell;
      any = true;
      const std::size_t j = static_cast<std::size_t>(s.idx % line);
      statuses[j] = static_cast<signed char>(s.status);
      for (std::size_t v = 0; v < fields.size() && v < s.values.size(); ++v) {
        values[v][j] = model::FieldKnown(v, s.status, s.values) ? s.values[v] : kMissing;
      }
      ++summary.stored;
    });
    flush();
    f.Close();
  } catch (...) {
    std::remove(partial.c_str());
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    std::remove(partial.c_str());
    throw NetcdfError("cannot rename " + partial + " to " + path + ": " + ec.message());
  }
  return summary;
}

}  // namespace hopsweep::netcdf
