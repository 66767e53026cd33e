#include "core/store/sample_rows_table.h"

#include <cmath>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/model/param_fields.h"
#include "core/model/sample_fields.h"
#include "core/model/units.h"
#include "core/store/point_reader.h"

namespace hopsweep::store {
namespace {

// Column layout: sweep_id | idx | parameters | status, message | outputs | provenance | cell ids.
struct Layout {
  int params = 0, outputs = 0;
  int first_param() const { return 2; }
  int status() const { return first_param() + params; }
  int message() const { return status() + 1; }
  int first_output() const { return message() + 1; }
  int first_provenance() const { return first_output() + outputs; }
  int cell_id() const { return first_provenance() + 6; }
  int cell_key() const { return cell_id() + 1; }
};

Layout TheLayout() {
  return {static_cast<int>(model::ParamFields().size()), static_cast<int>(model::SampleFields().size())};
}

std::string DeclareSql() {
  std::string sql = "CREATE TABLE x(sweep_id TEXT, idx INTEGER";
  for (const model::ParamField& p : model::ParamFields()) {
    sql += "," + std::string(p.name) + (p.type == model::ParamType::kText ? " TEXT" : " REAL");
  }
  sql += ",status TEXT,message TEXT";
  for (const model::SampleField& f : model::SampleFields()) sql += "," + std::string(f.name) + " REAL";
  return sql + ",worker_id TEXT,host TEXT,build_version TEXT,model_version INTEGER,wall_time_us REAL,"
               "created_at REAL,cell_id INTEGER,cell_key INTEGER)";
}

struct Table : sqlite3_vtab {
  sqlite3* db = nullptr;
  Layout layout;
};

struct Cursor : sqlite3_vtab_cursor {
  std::unique_ptr<Database> db;
  std::unique_ptr<BlockCache> cache;
  std::vector<std::string> sweeps;
  std::size_t next_sweep = 0;
  std::string sweep;  // whose points the reader gives (a linked one's block is another sweep's)
  std::optional<std::unordered_set<std::int64_t>> cells;
  std::uint64_t min_idx = 0;  // from idx > / >= constraints: earlier points are not read at all
  std::unique_ptr<PointReader> reader;
  PointRef point;
  bool eof = true;
  sqlite3_int64 rowid = 0;
};

// A constraint xBestIndex passes on to xFilter: the column and its operator.
struct Pushed {
  int column;
  int op;
};

const char* SqlOp(int op) {
  switch (op) {
    case SQLITE_INDEX_CONSTRAINT_EQ: return "=";
    case SQLITE_INDEX_CONSTRAINT_GT: return ">";
    case SQLITE_INDEX_CONSTRAINT_GE: return ">=";
    case SQLITE_INDEX_CONSTRAINT_LT: return "<";
    case SQLITE_INDEX_CONSTRAINT_LE: return "<=";
    default: return nullptr;
  }
}

int Connect(sqlite3* db, void*, int, const char* const*, sqlite3_vtab** out, char**) {
  const int rc = sqlite3_declare_vtab(db, DeclareSql().c_str());
  if (rc != SQLITE_OK) return rc;
  auto* table = new Table();
  table->db = db;
  table->layout = TheLayout();
  *out = table;
  return SQLITE_OK;
}

int Disconnect(sqlite3_vtab* vtab) {
  delete static_cast<Table*>(vtab);
  return SQLITE_OK;
}

bool IsCellParamColumn(const Layout& l, int column) {
  if (column == l.cell_id()) return true;
  if (column < l.first_param() || column >= l.status()) return false;
  return model::ParamFields()[static_cast<std::size_t>(column - l.first_param())].per_cell;
}

int BestIndex(sqlite3_vtab* vtab, sqlite3_index_info* info) {
  const Layout& l = static_cast<Table*>(vtab)->layout;
  std::ostringstream plan;  // "column:op " per argument after the sweep id
  int argument = 0;
  bool sweep = false;
  int prune = 0;
  for (int i = 0; i < info->nConstraint; ++i) {
    const auto& c = info->aConstraint[i];
    if (!c.usable) continue;
    if (c.iColumn == 0 && c.op == SQLITE_INDEX_CONSTRAINT_EQ && !sweep) {
      sweep = true;
      info->aConstraintUsage[i].argvIndex = 1;
    }
  }
  argument = sweep ? 1 : 0;
  for (int i = 0; i < info->nConstraint; ++i) {
    const auto& c = info->aConstraint[i];
    // idx > N or >= N (a keyset page: `after=`): the walk starts at N instead of reading past it.
    const bool idx_from = c.iColumn == 1 && (c.op == SQLITE_INDEX_CONSTRAINT_GT || c.op == SQLITE_INDEX_CONSTRAINT_GE);
    if (!c.usable || !SqlOp(c.op) || !(IsCellParamColumn(l, c.iColumn) || idx_from)) continue;
    info->aConstraintUsage[i].argvIndex = ++argument;
    plan << c.iColumn << ":" << static_cast<int>(c.op) << " ";
    ++prune;
  }
  // SQLite checks every constraint again on the rows given out: pruning needs no exactness.
  info->idxNum = sweep ? 1 : 0;
  const std::string text = plan.str();
  info->idxStr = sqlite3_mprintf("%s", text.c_str());
  info->needToFreeIdxStr = 1;
  if (sweep && info->nOrderBy == 1 && info->aOrderBy[0].iColumn == 1 && !info->aOrderBy[0].desc) {
    info->orderByConsumed = 1;  // one sweep's points come in idx order
  }
  double cost = sweep ? 1e6 : 1e9;
  for (int i = 0; i < prune; ++i) cost /= 10;
  info->estimatedCost = cost;
  info->estimatedRows = static_cast<sqlite3_int64>(cost);
  return SQLITE_OK;
}

int Open(sqlite3_vtab* vtab, sqlite3_vtab_cursor** out) {
  auto* cursor = new Cursor();
  cursor->db = std::make_unique<Database>(static_cast<Table*>(vtab)->db);
  cursor->cache = std::make_unique<BlockCache>(*cursor->db);
  *out = cursor;
  return SQLITE_OK;
}

int Close(sqlite3_vtab_cursor* c) {
  delete static_cast<Cursor*>(c);
  return SQLITE_OK;
}

int Fail(sqlite3_vtab_cursor* c, const std::exception& e) {
  sqlite3_free(c->pVtab->zErrMsg);
  c->pVtab->zErrMsg = sqlite3_mprintf("%s", e.what());
  return SQLITE_ERROR;
}

// Moves to the next point of the current sweep, or of the next one.
void Advance(Cursor& c) {
  for (;;) {
    if (c.reader && c.reader->Next(c.point)) {
      c.eof = false;
      ++c.rowid;
      return;
    }
    if (c.next_sweep >= c.sweeps.size()) {
      c.eof = true;
      return;
    }
    c.sweep = c.sweeps[c.next_sweep++];
    c.reader = std::make_unique<PointReader>(*c.db, *c.cache, c.sweep, c.cells, c.min_idx);
  }
}

// The cells whose parameters satisfy the pushed constraints (`plan` as BestIndex wrote it).
std::unordered_set<std::int64_t> MatchingCells(Database& db, const Layout& l, const std::vector<Pushed>& pushed,
                                               sqlite3_value** args) {
  std::string sql = "SELECT id FROM cells WHERE 1";
  for (const Pushed& p : pushed) {
    const std::string name = p.column == l.cell_id()
                                 ? "id"
                                 : std::string(model::ParamFields()[static_cast<std::size_t>(p.column - l.first_param())].name);
    sql += " AND " + name + " " + SqlOp(p.op) + " ?";
  }
  sqlite3_stmt* st = nullptr;
  db.Check(sqlite3_prepare_v2(db.get(), sql.c_str(), -1, &st, nullptr), "prepare");
  Statement statement(db, st);
  for (std::size_t i = 0; i < pushed.size(); ++i) sqlite3_bind_value(st, static_cast<int>(i) + 1, args[i]);
  std::unordered_set<std::int64_t> cells;
  while (statement.Step()) cells.insert(statement.Int(0));
  return cells;
}

int Filter(sqlite3_vtab_cursor* vc, int idx_num, const char* idx_str, int argc, sqlite3_value** argv) {
  auto& c = *static_cast<Cursor*>(vc);
  const Layout& l = static_cast<Table*>(vc->pVtab)->layout;
  try {
    c.sweeps.clear();
    c.next_sweep = 0;
    c.reader.reset();
    c.rowid = 0;
    int first_prune = 0;
    if (idx_num & 1) {
      const unsigned char* id = sqlite3_value_text(argv[0]);
      if (id) c.sweeps.emplace_back(reinterpret_cast<const char*>(id));
      first_prune = 1;
    } else {
      Statement all = c.db->Prepare("SELECT id FROM sweeps ORDER BY created_at");
      while (all.Step()) c.sweeps.push_back(all.Text(0));
    }
    std::vector<Pushed> pushed;
    std::istringstream plan(idx_str ? idx_str : "");
    for (std::string item; plan >> item;) {
      const auto colon = item.find(':');
      pushed.push_back({std::stoi(item.substr(0, colon)), std::stoi(item.substr(colon + 1))});
    }
    c.cells.reset();
    c.min_idx = 0;
    if (static_cast<int>(pushed.size()) + first_prune == argc) {
      std::vector<Pushed> on_cells;
      std::vector<sqlite3_value*> cell_args;
      for (std::size_t i = 0; i < pushed.size(); ++i) {
        sqlite3_value* value = argv[first_prune + static_cast<int>(i)];
        if (pushed[i].column == 1) {
          // floor: a bound that is not a whole number keeps the point below it, which SQLite's
          // own check of the constraint then drops; never a point too few.
          const double from = sqlite3_value_numeric_type(value) == SQLITE_NULL ? 0.0 : sqlite3_value_double(value);
          if (from > 0) c.min_idx = std::max(c.min_idx, static_cast<std::uint64_t>(std::floor(std::min(from, 1.8e19))));
          continue;
        }
        on_cells.push_back(pushed[i]);
        cell_args.push_back(value);
      }
      if (!on_cells.empty()) c.cells = MatchingCells(*c.db, l, on_cells, cell_args.data());
    }
    Advance(c);
    return SQLITE_OK;
  } catch (const std::exception& e) {
    return Fail(vc, e);
  }
}

int Next(sqlite3_vtab_cursor* vc) {
  try {
    Advance(*static_cast<Cursor*>(vc));
    return SQLITE_OK;
  } catch (const std::exception& e) {
    return Fail(vc, e);
  }
}

int Eof(sqlite3_vtab_cursor* vc) { return static_cast<Cursor*>(vc)->eof ? 1 : 0; }

void ResultText(sqlite3_context* out, std::string_view text) {
  sqlite3_result_text(out, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
}

void ResultParam(sqlite3_context* out, const model::ParamValue& v) {
  if (const double* d = std::get_if<double>(&v)) sqlite3_result_double(out, *d);
  else if (const std::string_view* t = std::get_if<std::string_view>(&v)) ResultText(out, *t);
  else sqlite3_result_null(out);
}

int Column(sqlite3_vtab_cursor* vc, sqlite3_context* out, int column) {
  auto& c = *static_cast<Cursor*>(vc);
  const Layout& l = static_cast<Table*>(vc->pVtab)->layout;
  const PointRef& p = c.point;
  const protocol::SampleColumns& s = p.block->samples;
  const std::size_t row = p.row;
  try {
    if (column == 0) {
      ResultText(out, c.sweep);
    } else if (column == 1) {
      sqlite3_result_int64(out, static_cast<sqlite3_int64>(p.idx));
    } else if (column < l.status()) {
      const model::ParamField& f = model::ParamFields()[static_cast<std::size_t>(column - l.first_param())];
      model::GaitParams gait = p.cell->gait;
      gait.touchdown_angle_rad = s.theta0_rad[row];
      ResultParam(out, f.get(p.cell->params, gait));
    } else if (column == l.status()) {
      ResultText(out, model::Name(s.statuses[row]));
    } else if (column == l.message()) {
      ResultText(out, s.message(row));
    } else if (column < l.first_provenance()) {
      const std::size_t f = static_cast<std::size_t>(column - l.first_output());
      // An output that needs a gait (or a result that was not computed) is unknown: NULL.
      if (!model::FieldKnown(f, s.statuses[row], s.row_values(row))) sqlite3_result_null(out);
      else sqlite3_result_double(out, s.value(row, f));
    } else if (column < l.first_provenance() + 3) {
      const Provenance& who = c.cache->ProvenanceOf(p.block->provenance);
      const int k = column - l.first_provenance();
      ResultText(out, k == 0 ? who.worker_id : k == 1 ? who.host : who.build_version);
    } else if (column == l.first_provenance() + 3) {
      sqlite3_result_int64(out, p.block->model_version);
    } else if (column == l.first_provenance() + 4) {
      sqlite3_result_double(out, s.wall_time_us[row]);
    } else if (column == l.first_provenance() + 5) {
      sqlite3_result_double(out, p.block->created_at);
    } else if (column == l.cell_id()) {
      sqlite3_result_int64(out, p.cell->id);
    } else {
      sqlite3_result_int64(out, static_cast<sqlite3_int64>(p.cell->key));
    }
    return SQLITE_OK;
  } catch (const std::exception& e) {
    sqlite3_result_error(out, e.what(), -1);
    return SQLITE_ERROR;
  }
}

int Rowid(sqlite3_vtab_cursor* vc, sqlite3_int64* rowid) {
  *rowid = static_cast<Cursor*>(vc)->rowid;
  return SQLITE_OK;
}

sqlite3_module MakeModule() {
  sqlite3_module m{};
  m.iVersion = 0;
  m.xCreate = nullptr;  // eponymous only: it is never created in a file
  m.xConnect = Connect;
  m.xBestIndex = BestIndex;
  m.xDisconnect = Disconnect;
  m.xDestroy = Disconnect;
  m.xOpen = Open;
  m.xClose = Close;
  m.xFilter = Filter;
  m.xNext = Next;
  m.xEof = Eof;
  m.xColumn = Column;
  m.xRowid = Rowid;
  return m;
}

const sqlite3_module kModule = MakeModule();

}  // namespace

void RegisterSampleRowsTable(sqlite3* db) {
  if (sqlite3_create_module(db, "sample_rows", &kModule, nullptr) != SQLITE_OK) {
    throw StoreError(std::string("cannot register the sample_rows table: ") + sqlite3_errmsg(db));
  }
}

}  // namespace hopsweep::store
