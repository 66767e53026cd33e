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

// The file's dimensions, their coordinates and the variables, as defined in its header.
struct Header {
  std::vector<int> dims;
  std::vector<std::pair<const Coordinate*, int>> coordinates;
  std::string auxiliary;           // the coordinates attribute: every coordinate not a dimension's own
  std::vector<std::size_t> chunk;  // one theta0 line: the writes are one chunk each, in order
  std::vector<int> vars;           // one per model::SampleFields(), in order
  int status_var = -1;
};

void DefineDimensions(File& f, const GridLayout& layout, Header& h) {
  for (const Dimension& d : layout.dimensions) {
    int dim = -1;
    f.Check(nc_def_dim(f.id(), d.name.c_str(), d.size, &dim), "define a dimension in");
    h.dims.push_back(dim);
  }
  for (std::size_t i = 0; i < layout.dimensions.size(); ++i) {
    for (const Coordinate& c : layout.dimensions[i].coordinates) {
      h.coordinates.push_back({&c, DefineCoordinate(f, c, h.dims[i])});
      if (c.name != layout.dimensions[i].name) h.auxiliary += (h.auxiliary.empty() ? "" : " ") + c.name;
    }
  }
  for (const Coordinate& c : layout.scalars) {
    h.coordinates.push_back({&c, DefineCoordinate(f, c, -1)});
    h.auxiliary += (h.auxiliary.empty() ? "" : " ") + c.name;
  }
  h.chunk.assign(h.dims.size(), 1);
  if (!h.chunk.empty()) h.chunk.back() = layout.line;  // 1 unless theta0 is the last dimension
}

// A variable over every dimension, chunked by line, with its fill value.
template <class Fill>
int DefineGridVariable(File& f, const Header& h, const char* name, nc_type type, const Fill* fill) {
  int var = -1;
  f.Check(nc_def_var(f.id(), name, type, static_cast<int>(h.dims.size()), h.dims.data(), &var), "define a variable in");
  if (!h.dims.empty()) f.Check(nc_def_var_chunking(f.id(), var, NC_CHUNKED, h.chunk.data()), "chunk a variable in");
  f.Check(nc_def_var_fill(f.id(), var, NC_FILL, fill), "set a fill value in");
  return var;
}

void DefineVariables(File& f, Header& h) {
  for (const model::SampleField& field : model::SampleFields()) {
    const int var = DefineGridVariable(f, h, std::string(field.name).c_str(), NC_DOUBLE, &kMissing);
    f.Text(var, "long_name", std::string(field.label));
    if (!field.unit.empty()) f.Text(var, "units", UdunitsOf(field.unit));
    if (!h.auxiliary.empty()) f.Text(var, "coordinates", h.auxiliary);
    h.vars.push_back(var);
  }
  h.status_var = DefineGridVariable(f, h, "status", NC_BYTE, &kNoStatus);
  std::vector<signed char> flags;
  for (model::SampleStatus s : model::AllSampleStatuses()) flags.push_back(static_cast<signed char>(s));
  f.Check(nc_put_att_schar(f.id(), h.status_var, "flag_values", NC_BYTE, flags.size(), flags.data()),
          "write an attribute of");
  f.Text(h.status_var, "flag_meanings", StatusMeanings());
  f.Text(h.status_var, "long_name", "outcome of the sample (-1: not stored)");
  if (!h.auxiliary.empty()) f.Text(h.status_var, "coordinates", h.auxiliary);
}

void WriteGlobalAttributes(File& f, const store::SweepRow& sweep) {
  f.Text(NC_GLOBAL, "Conventions", "CF-1.8");
  f.Text(NC_GLOBAL, "title", sweep.name);
  f.Text(NC_GLOBAL, "institution", "hopsweep");
  f.Text(NC_GLOBAL, "source", "hopsweep, " + std::string(HOPSWEEP_BUILD_VERSION) + ", model version " +
                                  std::to_string(HOPSWEEP_MODEL_VERSION));
  f.Text(NC_GLOBAL, "hopsweep_sweep_id", sweep.id);
  f.Text(NC_GLOBAL, "hopsweep_sweep_state", std::string(protocol::Name(sweep.state)));
  f.Text(NC_GLOBAL, "hopsweep_owner", sweep.owner);
  f.Text(NC_GLOBAL, "hopsweep_spec", sweep.spec_text);
}

// One theta0 line of every variable, buffered and written as one chunk when the walk leaves it.
class LineWriter {
 public:
  LineWriter(File& f, const GridLayout& layout, const Header& h)
      : f_(f), layout_(layout), h_(h), values_(h.vars.size(), std::vector<double>(layout.line, kMissing)),
        statuses_(layout.line, kNoStatus), start_(h.dims.size(), 0) {}

  void Add(const store::StoredSample& s) {
    const std::uint64_t cell = s.idx / layout_.line;
    if (any_ && cell != current_) Flush();
    current_ = cell;
    any_ = true;
    const std::size_t j = static_cast<std::size_t>(s.idx % layout_.line);
    statuses_[j] = static_cast<signed char>(s.status);
    for (std::size_t v = 0; v < values_.size() && v < s.values.size(); ++v) {
      values_[v][j] = model::FieldKnown(v, s.status, s.values) ? s.values[v] : kMissing;
    }
  }

  void Flush() {
    if (!any_) return;
    // The line's first point decoded over the swept dimensions (each unswept axis has one
    // value, so it adds nothing to the index).
    std::uint64_t rest = current_ * layout_.line;
    for (std::size_t d = h_.dims.size(); d-- > 0;) {
      start_[d] = static_cast<std::size_t>(rest % layout_.dimensions[d].size);
      rest /= layout_.dimensions[d].size;
    }
    for (std::size_t v = 0; v < h_.vars.size(); ++v) {
      f_.Check(nc_put_vara_double(f_.id(), h_.vars[v], start_.data(), h_.chunk.data(), values_[v].data()), "write");
      std::fill(values_[v].begin(), values_[v].end(), kMissing);
    }
    f_.Check(nc_put_vara_schar(f_.id(), h_.status_var, start_.data(), h_.chunk.data(), statuses_.data()), "write");
    std::fill(statuses_.begin(), statuses_.end(), kNoStatus);
    any_ = false;
  }

 private:
  File& f_;
  const GridLayout& layout_;
  const Header& h_;
  std::vector<std::vector<double>> values_;
  std::vector<signed char> statuses_;
  std::vector<std::size_t> start_;
  std::uint64_t current_ = 0;
  bool any_ = false;
};

// The grid points of the sweep into the file; how many were stored.
std::uint64_t WriteSamples(File& f, store::ResultsStore& store, const std::string& sweep_id, const GridLayout& layout,
                           const Header& h) {
  LineWriter lines(f, layout, h);
  std::uint64_t stored = 0;
  store.ForEachSample(sweep_id, [&](const store::StoredCell&, const store::StoredSample& s) {
    if (s.role != protocol::SampleRole::kGridPoint || s.idx >= layout.points) return;
    lines.Add(s);
    ++stored;
  });
  lines.Flush();
  return stored;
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
    Header h;
    DefineDimensions(f, layout, h);
    DefineVariables(f, h);
    WriteGlobalAttributes(f, sweep);
    f.Check(nc_enddef(f.id()), "finish the header of");
    for (const auto& [c, var] : h.coordinates) WriteCoordinate(f, *c, var);
    summary.stored = WriteSamples(f, store, sweep.id, layout, h);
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
