#include "core/store/where_filter.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "core/store/sqlite.h"

namespace hopsweep::store {
namespace {

struct Token {
  enum Kind { kName, kNumber, kString, kOperator, kOpen, kClose, kEnd } kind;
  std::string text;
  std::size_t position;
};

std::vector<Token> Tokenize(const std::string& s) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
    const std::size_t start = i;
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_')) ++i;
      tokens.push_back({Token::kName, s.substr(start, i - start), start});
    } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' ||
               ((c == '-' || c == '+') && i + 1 < s.size() &&
                (std::isdigit(static_cast<unsigned char>(s[i + 1])) || s[i + 1] == '.'))) {
      char* end = nullptr;
      std::strtod(s.c_str() + i, &end);
      i = static_cast<std::size_t>(end - s.c_str());
      if (i == start) throw FilterError("bad filter at position " + std::to_string(start) + ": bad number");
      tokens.push_back({Token::kNumber, s.substr(start, i - start), start});
    } else if (c == '\'' || c == '"') {
      const std::size_t close = s.find(c, i + 1);
      if (close == std::string::npos) {
        throw FilterError("bad filter at position " + std::to_string(start) + ": unterminated string");
      }
      tokens.push_back({Token::kString, s.substr(i + 1, close - i - 1), start});
      i = close + 1;
    } else if (c == '(' || c == ')') {
      tokens.push_back({c == '(' ? Token::kOpen : Token::kClose, std::string(1, c), start});
      ++i;
    } else if (c == '<' || c == '>' || c == '=' || c == '!') {
      ++i;
      if (i < s.size() && s[i] == '=') ++i;
      std::string op = s.substr(start, i - start);
      if (op == "!") {
        throw FilterError("bad filter at position " + std::to_string(start) + ": '!' must be '!='");
      }
      if (op == "==") op = "=";
      tokens.push_back({Token::kOperator, op, start});
    } else {
      throw FilterError("bad filter at position " + std::to_string(start) +
                        ": unexpected character '" + c + "'");
    }
  }
  tokens.push_back({Token::kEnd, "", s.size()});
  return tokens;
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// expr := and_expr ('or' and_expr)* ; and_expr := unary ('and' unary)* ;
// unary := 'not' unary | '(' expr ')' | name op literal
class Compiler {
 public:
  Compiler(std::vector<Token> tokens, const std::vector<std::string>& columns)
      : tokens_(std::move(tokens)), columns_(columns) {}

  SqlFilter Compile() {
    SqlFilter filter;
    filter.sql = Or(filter);
    if (Peek().kind != Token::kEnd) Fail(Peek(), "'and', 'or' or the end of the filter");
    return filter;
  }

 private:
  const Token& Peek() const { return tokens_[pos_]; }
  const Token& Next() { return tokens_[pos_++]; }
  bool PeekWord(const char* word) const {
    return Peek().kind == Token::kName && Lower(Peek().text) == word;
  }
  [[noreturn]] void Fail(const Token& t, const std::string& expected) const {
    const std::string seen = t.kind == Token::kEnd ? "the end" : "'" + t.text + "'";
    throw FilterError("bad filter at position " + std::to_string(t.position) + ": expected " +
                      expected + ", found " + seen);
  }

  // A chain of 'or' (or of 'and') is one flat parenthesised list, not one pair of parentheses
  // per operator: SQLite's parser has a fixed stack (about 100 entries), and a left-nested
  // chain of ~90 terms overflows it ("parser stack overflow") although the filter is valid.
  std::string Or(SqlFilter& f) { return Chain(f, "or", " OR ", &Compiler::And); }
  std::string And(SqlFilter& f) { return Chain(f, "and", " AND ", &Compiler::Unary); }
  std::string Chain(SqlFilter& f, const char* word, const char* sql_word, std::string (Compiler::*term)(SqlFilter&)) {
    std::string sql = (this->*term)(f);
    if (!PeekWord(word)) return sql;
    while (PeekWord(word)) {
      Next();
      sql += sql_word + (this->*term)(f);
    }
    return "(" + sql + ")";
  }
  std::string Unary(SqlFilter& f) {
    // Each 'not' and '(' goes one level deeper; a bound keeps a hostile filter from exhausting
    // the stack of the thread that compiles it (the coordinator compiles remote queries).
    if (++depth_ > kMaxFilterNesting) {
      throw FilterError("bad filter at position " + std::to_string(Peek().position) + ": nested deeper than " +
                        std::to_string(kMaxFilterNesting) + " levels of 'not' and '('");
    }
    std::string sql;
    if (PeekWord("not")) {
      Next();
      sql = "(NOT " + Unary(f) + ")";
    } else if (Peek().kind == Token::kOpen) {
      Next();
      sql = Or(f);
      if (Peek().kind != Token::kClose) Fail(Peek(), "')'");
      Next();
    } else {
      sql = Comparison(f);
    }
    --depth_;
    return sql;
  }
  std::string Comparison(SqlFilter& f) {
    if (++comparisons_ > kMaxFilterComparisons) {
      throw FilterError("bad filter at position " + std::to_string(Peek().position) + ": more than " +
                        std::to_string(kMaxFilterComparisons) + " comparisons");
    }
    const Token& name = Next();
    if (name.kind != Token::kName) Fail(name, "a column name");
    if (std::find(columns_.begin(), columns_.end(), name.text) == columns_.end()) {
      throw FilterError("bad filter at position " + std::to_string(name.position) +
                        ": unknown column '" + name.text + "' (see the CSV header of query)");
    }
    const Token& op = Next();
    if (op.kind != Token::kOperator) Fail(op, "one of = != < <= > >=");
    const Token& value = Next();
    if (value.kind == Token::kNumber) f.values.emplace_back(std::strtod(value.text.c_str(), nullptr));
    else if (value.kind == Token::kString) f.values.emplace_back(value.text);
    else Fail(value, "a number or a 'quoted string'");
    const std::string& column = name.text;  // checked against the known columns above
    return column + " " + op.text + " ?";
  }

  std::vector<Token> tokens_;
  const std::vector<std::string>& columns_;
  int depth_ = 0;
  int comparisons_ = 0;
  std::size_t pos_ = 0;
};

// SQLite's parser has a fixed stack (about 100 entries): a filter within our own caps can still be
// too deeply nested for it, and that would surface only when the query runs, as a database
// error. Preparing the filter once against an empty table of the same columns, inside as many
// parentheses as any query that embeds it adds (core/store/results_queries.cc,
// client/serve/sample_query.cc), turns that into a filter error at compile time.
void CheckPrepares(const SqlFilter& filter, const std::vector<std::string>& columns) {
  if (filter.sql.empty()) return;
  Database scratch(":memory:", Database::Mode::kReadWrite);
  std::string table = "CREATE TABLE f(";
  for (std::size_t i = 0; i < columns.size(); ++i) table += (i > 0 ? ",\"" : "\"") + columns[i] + "\"";
  scratch.Execute(table + ")");
  sqlite3_stmt* statement = nullptr;
  const std::string sql = "SELECT 1 FROM f WHERE 1 = ? AND (((" + filter.sql + ")) AND 1)";
  const int code = sqlite3_prepare_v2(scratch.get(), sql.c_str(), -1, &statement, nullptr);
  const std::string why = sqlite3_errmsg(scratch.get());
  sqlite3_finalize(statement);
  if (code != SQLITE_OK) {
    throw FilterError("bad filter: too deeply nested for the database (" + why +
                      "); write it with fewer nested parentheses and 'not's");
  }
}

}  // namespace

SqlFilter CompileFilter(const std::string& expression, const std::vector<std::string>& columns) {
  if (expression.size() > kMaxFilterLength) {
    throw FilterError("bad filter: " + std::to_string(expression.size()) + " characters, at most " +
                      std::to_string(kMaxFilterLength) + " allowed");
  }
  if (std::all_of(expression.begin(), expression.end(),
                  [](unsigned char c) { return std::isspace(c) != 0; })) {
    return {};
  }
  SqlFilter filter = Compiler(Tokenize(expression), columns).Compile();
  CheckPrepares(filter, columns);
  return filter;
}

}  // namespace hopsweep::store
