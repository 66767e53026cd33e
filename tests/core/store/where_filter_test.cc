#include "core/store/where_filter.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <string>
#include <variant>
#include <vector>

#include "core/store/results_store.h"
#include "core/store/sqlite.h"

namespace hopsweep::store {
namespace {

using Value = std::variant<double, std::string>;

const std::vector<std::string>& Columns() {
  static const std::vector<std::string> columns = ResultsStore::QueryColumns();
  return columns;
}

SqlFilter Compile(const std::string& expression) { return CompileFilter(expression, Columns()); }

// The FilterError message for `expression`; fails the test if it compiles.
std::string ErrorOf(const std::string& expression) {
  try {
    const SqlFilter f = Compile(expression);
    ADD_FAILURE() << "compiled \"" << expression << "\" to " << f.sql;
  } catch (const FilterError& e) {
    return e.what();
  }
  return "";
}

std::size_t Placeholders(const std::string& sql) {
  return static_cast<std::size_t>(std::count(sql.begin(), sql.end(), '?'));
}

// ---------------------------------------------------------------------------------------------
// What compiles, and to what.

TEST(CompileFilter, SingleComparison) {
  const SqlFilter f = Compile("ehat < 6");
  EXPECT_EQ(f.sql, "ehat < ?");
  EXPECT_EQ(f.values, (std::vector<Value>{6.0}));
}

TEST(CompileFilter, IdxIsTheSweepsIndex) {
  const SqlFilter f = Compile("idx >= 100");
  EXPECT_EQ(f.sql, "idx >= ?");
  EXPECT_EQ(f.values, (std::vector<Value>{100.0}));
}

TEST(CompileFilter, EveryOperator) {
  for (const char* op : {"=", "!=", "<", "<=", ">", ">="}) {
    const SqlFilter f = Compile(std::string("ehat ") + op + " 1");
    EXPECT_EQ(f.sql, std::string("ehat ") + op + " ?") << op;
  }
  EXPECT_EQ(Compile("ehat == 1").sql, "ehat = ?");  // == is an alias of =
  EXPECT_EQ(Compile("ehat<=1").sql, "ehat <= ?");   // no spaces needed
  EXPECT_EQ(Compile("ehat<-1").values, (std::vector<Value>{-1.0}));
}

TEST(CompileFilter, AndBindsTighterThanOr) {
  const SqlFilter f = Compile("ehat < 6 and model = 'full' or idx >= 3");
  EXPECT_EQ(f.sql, "((ehat < ? AND model = ?) OR idx >= ?)");
  EXPECT_EQ(f.values, (std::vector<Value>{6.0, std::string("full"), 3.0}));
}

TEST(CompileFilter, ParenthesesGroup) {
  const SqlFilter f = Compile("ehat < 6 and (model = 'full' or theta0_deg >= 20)");
  EXPECT_EQ(f.sql, "(ehat < ? AND (model = ? OR theta0_deg >= ?))");
  EXPECT_EQ(f.values, (std::vector<Value>{6.0, std::string("full"), 20.0}));
  EXPECT_EQ(Compile("((ehat < 6))").sql, "ehat < ?");
}

TEST(CompileFilter, NotNegatesTheNextTerm) {
  EXPECT_EQ(Compile("not status = 'falls'").sql, "(NOT status = ?)");
  EXPECT_EQ(Compile("not not status = 'falls'").sql, "(NOT (NOT status = ?))");
  EXPECT_EQ(Compile("not (ehat < 1 or ehat > 5) and k > 0").sql,
            "((NOT (ehat < ? OR ehat > ?)) AND k > ?)");
}

TEST(CompileFilter, KeywordsAreCaseInsensitive) {
  EXPECT_EQ(Compile("ehat < 6 AND k > 1 Or NOT m = 2").sql,
            "((ehat < ? AND k > ?) OR (NOT m = ?))");
}

TEST(CompileFilter, TheIssueExample) {
  const SqlFilter f =
      Compile("ehat < 6 and (model = 'full' or theta0_deg >= 20) and not status = 'falls'");
  EXPECT_EQ(f.sql, "(ehat < ? AND (model = ? OR theta0_deg >= ?) AND (NOT status = ?))");
  EXPECT_EQ(f.values,
            (std::vector<Value>{6.0, std::string("full"), 20.0, std::string("falls")}));
}

TEST(CompileFilter, Numbers) {
  struct Case {
    const char* text;
    double value;
  };
  for (const Case& c : {Case{"3", 3.0}, Case{"-1", -1.0}, Case{"+2", 2.0}, Case{"2.5", 2.5},
                        Case{".5", 0.5}, Case{"-.25", -0.25}, Case{"1e6", 1e6}, Case{"2.5E-3", 2.5e-3},
                        Case{"-4e+2", -400.0}}) {
    const SqlFilter f = Compile(std::string("ehat > ") + c.text);
    ASSERT_EQ(f.values.size(), 1u) << c.text;
    ASSERT_TRUE(std::holds_alternative<double>(f.values[0])) << c.text;
    EXPECT_EQ(std::get<double>(f.values[0]), c.value) << c.text;
  }
}

TEST(CompileFilter, Strings) {
  EXPECT_EQ(Compile("model = 'full'").values, (std::vector<Value>{std::string("full")}));
  EXPECT_EQ(Compile("model = \"full\"").values, (std::vector<Value>{std::string("full")}));
  EXPECT_EQ(Compile("message = ''").values, (std::vector<Value>{std::string("")}));
  // The other quote is an ordinary character inside a string.
  EXPECT_EQ(Compile("message = \"it's\"").values, (std::vector<Value>{std::string("it's")}));
  // A number in quotes stays a string.
  const SqlFilter f = Compile("host = '42'");
  ASSERT_EQ(f.values.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<std::string>(f.values[0]));
}

TEST(CompileFilter, EveryQueryColumnIsAccepted) {
  for (const std::string& column : Columns()) {
    EXPECT_NO_THROW(Compile(column + " = 1")) << column;
  }
}

TEST(CompileFilter, LiteralsAreBoundNeverInlined) {
  const SqlFilter f =
      Compile("ehat < 12345.678 and host = 'secret-host' or theta0_deg >= -9.5e-3");
  EXPECT_EQ(Placeholders(f.sql), f.values.size());
  EXPECT_EQ(f.values.size(), 3u);
  EXPECT_EQ(f.sql.find("12345"), std::string::npos) << f.sql;
  EXPECT_EQ(f.sql.find("secret"), std::string::npos) << f.sql;
  EXPECT_EQ(f.sql.find("9.5"), std::string::npos) << f.sql;
  EXPECT_EQ(f.sql.find('\''), std::string::npos) << f.sql;
  EXPECT_EQ(f.values, (std::vector<Value>{12345.678, std::string("secret-host"), -9.5e-3}));
}

TEST(CompileFilter, EmptyExpressionIsNoFilter) {
  for (const char* text : {"", " ", "   ", "\t", " \t "}) {
    const SqlFilter f = Compile(text);
    EXPECT_TRUE(f.sql.empty()) << "'" << text << "'";
    EXPECT_TRUE(f.values.empty()) << "'" << text << "'";
  }
}

TEST(CompileFilter, WhitespaceOnlyExpressionIsNoFilter) {
  // The tokenizer skips any whitespace (isspace); a filter of only whitespace is empty too,
  // e.g. a --where value that ends up as a newline from a shell script.
  for (const char* text : {"\n", " \r\n", "\t\n "}) {
    SqlFilter f;
    EXPECT_NO_THROW(f = Compile(text)) << "whitespace only";
    EXPECT_TRUE(f.sql.empty());
  }
}

// ---------------------------------------------------------------------------------------------
// What is rejected, and how.

TEST(CompileFilterRejects, UnknownColumnByName) {
  EXPECT_EQ(ErrorOf("ehat < 1 and energy > 2"),
            "bad filter at position 13: unknown column 'energy' (see the CSV header of query)");
  // Names are exact: column names are case-sensitive (L and l differ).
  EXPECT_NE(ErrorOf("EHAT < 1").find("unknown column 'EHAT'"), std::string::npos);
  EXPECT_NE(ErrorOf("samples = 1").find("unknown column 'samples'"), std::string::npos);
}

TEST(CompileFilterRejects, DanglingOperator) {
  EXPECT_EQ(ErrorOf("ehat < 1 and"),
            "bad filter at position 12: expected a column name, found the end");
  EXPECT_NE(ErrorOf("ehat < 1 or or ehat > 2").find("bad filter at position 12"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("ehat < < 1"),
            "bad filter at position 7: expected a number or a 'quoted string', found '<'");
}

TEST(CompileFilterRejects, MissingValueOrOperator) {
  EXPECT_EQ(ErrorOf("ehat <"),
            "bad filter at position 6: expected a number or a 'quoted string', found the end");
  EXPECT_EQ(ErrorOf("ehat"), "bad filter at position 4: expected one of = != < <= > >=, found the end");
  EXPECT_EQ(ErrorOf("ehat 5"), "bad filter at position 5: expected one of = != < <= > >=, found '5'");
  EXPECT_EQ(ErrorOf("< 5"), "bad filter at position 0: expected a column name, found '<'");
  // A column is not a value.
  EXPECT_EQ(ErrorOf("ehat < xdot0"),
            "bad filter at position 7: expected a number or a 'quoted string', found 'xdot0'");
}

TEST(CompileFilterRejects, UnterminatedString) {
  EXPECT_EQ(ErrorOf("status = 'ok"), "bad filter at position 9: unterminated string");
  EXPECT_EQ(ErrorOf("status = \"ok'"), "bad filter at position 9: unterminated string");
}

TEST(CompileFilterRejects, StrayCharacter) {
  EXPECT_EQ(ErrorOf("ehat < 1 ; "), "bad filter at position 9: unexpected character \';\'");
  EXPECT_EQ(ErrorOf("ehat < 1 && k > 2"), "bad filter at position 9: unexpected character \'&\'");
  EXPECT_EQ(ErrorOf("ehat ! 1"), "bad filter at position 5: \'!\' must be \'!=\'");
  EXPECT_NE(ErrorOf("ehat < 1 -- comment").find("position"), std::string::npos);
}

TEST(CompileFilterRejects, UnbalancedParentheses) {
  EXPECT_EQ(ErrorOf("(ehat < 1"), "bad filter at position 9: expected ')', found the end");
  EXPECT_EQ(ErrorOf("ehat < 1)"),
            "bad filter at position 8: expected 'and', 'or' or the end of the filter, found ')'");
  EXPECT_EQ(ErrorOf("()"), "bad filter at position 1: expected a column name, found ')'");
}

TEST(CompileFilterRejects, TrailingJunk) {
  EXPECT_EQ(ErrorOf("ehat < 1 k > 2"),
            "bad filter at position 9: expected 'and', 'or' or the end of the filter, found 'k'");
  EXPECT_NE(ErrorOf("ehat < 1.2.3").find("position 10"), std::string::npos);
}

TEST(CompileFilterRejects, InjectionAttempts) {
  EXPECT_EQ(ErrorOf("ehat < 1; DROP TABLE samples"), "bad filter at position 8: unexpected character \';\'");
  // 1=1 is not a comparison of a column.
  EXPECT_EQ(ErrorOf("status = 'x' or 1=1"),
            "bad filter at position 16: expected a column name, found '1'");
  EXPECT_NE(ErrorOf("status = 'x' or 'a' = 'a'").find("expected a column name"), std::string::npos);
  // Closing the quote early leaves a second string where 'and'/'or' must come.
  EXPECT_NE(ErrorOf("status = 'x'' or ''='").find("expected 'and', 'or'"), std::string::npos);
  // A name that is SQL but not a column.
  EXPECT_NE(ErrorOf("sqlite_master = 1").find("unknown column"), std::string::npos);
}

TEST(CompileFilter, SqlInsideAStringIsOnlyAValue) {
  const SqlFilter f = Compile("status = \"x'; DROP TABLE samples; --\"");
  EXPECT_EQ(f.sql, "status = ?");
  EXPECT_EQ(f.values, (std::vector<Value>{std::string("x'; DROP TABLE samples; --")}));
}

}  // namespace
namespace {

// A hostile filter is refused with a clear message before it can exhaust the compiler's stack
// (10^6 nested parentheses overflowed the coordinator's query thread before the bound).
TEST(CompileFilter, DeepNestingAndLongFiltersAreRefusedClearly) {
  const std::string deep = std::string(1000000, '(') + "ehat < 1" + std::string(1000000, ')');
  try {
    CompileFilter(deep, Columns());
    FAIL() << "a filter of 10^6 nested parentheses compiled";
  } catch (const FilterError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 4096"), std::string::npos) << e.what();
  }
  std::string nested = "ehat < 1";
  for (int i = 0; i < kMaxFilterNesting; ++i) nested = "not (" + nested + ")";
  try {
    CompileFilter(nested, Columns());
    FAIL() << "a filter nested " << 2 * kMaxFilterNesting << " levels deep compiled";
  } catch (const FilterError& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper than 64"), std::string::npos) << e.what();
  }
  // Just inside the bound still compiles.
  std::string ok = "ehat < 1";
  for (int i = 0; i < kMaxFilterNesting / 2 - 1; ++i) ok = "not (" + ok + ")";
  EXPECT_NO_THROW(CompileFilter(ok, Columns()));
}

// A long chain of 'or' is one flat list in SQL: a 90-term filter (under the length cap) used to
// nest 90 pairs of parentheses and overflow SQLite's parser stack when the query ran.
TEST(CompileFilter, LongChainsAreFlatAndPrepare) {
  std::string chain = "ehat < 0";
  for (int i = 1; i < 90; ++i) chain += " or ehat < " + std::to_string(i);
  const SqlFilter f = Compile(chain);
  EXPECT_EQ(std::count(f.sql.begin(), f.sql.end(), '('), 1) << f.sql;
  EXPECT_EQ(f.values.size(), 90u);
  EXPECT_EQ(Compile("ehat < 1 or k > 2 or m = 3").sql, "(ehat < ? OR k > ? OR m = ?)");
  EXPECT_EQ(Compile("ehat < 1 and k > 2 and m = 3 or h = 4").sql, "((ehat < ? AND k > ? AND m = ?) OR h = ?)");
}

// The harm the flat form removes: the same 90-term chain with a pair of parentheses per term (each
// term wrapping the rest), as a recursive compiler writes it, does not prepare in SQLite (its
// parser stack is ~100 entries):
// the dashboard answered such a filter 503 "database cannot be read", and its CSV route 200
// with an empty body. The flat form of the same chain prepares.
TEST(CompileFilter, TheSameChainNestedPerTermDoesNotEvenPrepare) {
  Database db(":memory:", Database::Mode::kReadWrite);
  db.Execute("CREATE TABLE f(ehat)");
  auto prepares = [&](const std::string& where) {
    sqlite3_stmt* statement = nullptr;
    const int code = sqlite3_prepare_v2(db.get(), ("SELECT 1 FROM f WHERE " + where).c_str(), -1, &statement, nullptr);
    sqlite3_finalize(statement);
    return code == SQLITE_OK;
  };
  std::string chain = "ehat < 0", nested = "ehat < ?";
  for (int i = 1; i < 90; ++i) {
    chain += " or ehat < " + std::to_string(i);
    nested = "(ehat < ? OR " + nested + ")";
  }
  EXPECT_FALSE(prepares(nested)) << "90 nested pairs of parentheses prepared: the old harm is gone anyway";
  EXPECT_TRUE(prepares(Compile(chain).sql));
}

TEST(CompileFilterRejects, TooManyComparisons) {
  std::string chain = "ehat < 0";
  for (int i = 1; i < kMaxFilterComparisons; ++i) chain += " or k>" + std::to_string(i);
  EXPECT_NO_THROW(Compile(chain));
  try {
    Compile(chain + " or m>1");
    FAIL() << "a filter of " << kMaxFilterComparisons + 1 << " comparisons compiled";
  } catch (const FilterError& e) {
    EXPECT_NE(std::string(e.what()).find("more than 256 comparisons"), std::string::npos) << e.what();
  }
}

// Within our own nesting cap but deeper than SQLite's parser takes: refused as a filter error
// when compiled (a 400 from the dashboard), never a database error when the query runs.
TEST(CompileFilterRejects, NestingTooDeepForTheDatabase) {
  std::string nested = "ehat < 1";
  for (int i = 0; i < 30; ++i) nested = "(k > 1 and (" + nested + ") or m < 2)";
  try {
    Compile(nested);
    FAIL() << "a filter too deep for SQLite compiled";
  } catch (const FilterError& e) {
    EXPECT_NE(std::string(e.what()).find("too deeply nested for the database"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hopsweep::store
