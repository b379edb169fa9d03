// The grammar on its own (grammar/hatp_grammar.hpp), PEGTL style: `analyze()` finds no cycle
// without progress, and each rule accepts, rejects locally (another alternative may still
// match) or rejects globally (a syntax error) the inputs of its table.
#include <catch2/catch.hpp>

#include "hatp_errors.hpp"
#include "hatp_grammar.hpp"

#include "common/lexical.hpp"
#include "parser/operators.hpp"

#include <tao/pegtl/contrib/analyze.hpp>

#include <string>
#include <vector>

namespace {

namespace pegtl = tao::pegtl;
namespace g = hatp::grammar;

enum class Result { success, local_failure, global_failure };

const char* to_string(Result r) {
    return r == Result::success ? "success" : r == Result::local_failure ? "local_failure" : "global_failure";
}

// Matches the whole input against Rule with PEGTL's default control (no recovery recording).
template <typename Rule>
Result match(const std::string& input) {
    pegtl::memory_input in(input.data(), input.size(), "test");
    try {
        return pegtl::parse<pegtl::seq<Rule, pegtl::eof>>(in) ? Result::success : Result::local_failure;
    } catch (const pegtl::parse_error&) {
        return Result::global_failure;
    }
}

struct Row {
    std::string input;
    Result expected;
};

template <typename Rule>
void verify(const std::vector<Row>& rows) {
    for (const Row& row : rows) {
        INFO("input: " << row.input);
        CHECK(to_string(match<Rule>(row.input)) == std::string(to_string(row.expected)));
    }
}

constexpr Result ok = Result::success;
constexpr Result no = Result::local_failure;
constexpr Result error = Result::global_failure;

} // namespace

TEST_CASE("the grammar has no cycle without progress", "[grammar]") {
    REQUIRE(tao::pegtl::analyze<g::file>(-1) == 0);
}

// Every keyword rule of the grammar, as the specification lists the keywords.
using keyword_rules = pegtl::sor<g::kw_domain, g::kw_place, g::kw_type, g::kw_object, g::kw_enum, g::kw_agent, g::kw_controllable,
                                 g::kw_uncontrollable, g::kw_attribute, g::kw_observable, g::kw_inferable, g::kw_hidden,
                                 g::kw_action, g::kw_task, g::kw_method, g::kw_trigger, g::kw_by, g::kw_when, g::kw_pre,
                                 g::kw_done, g::kw_effect, g::kw_cost, g::kw_if, g::kw_else, g::kw_and, g::kw_or, g::kw_not,
                                 g::kw_true, g::kw_false, g::kw_bool, g::kw_int, g::kw_self, g::kw_problem, g::kw_init,
                                 g::kw_belief, g::kw_agenda, g::kw_first, g::kw_sweep, g::kw_of, g::kw_vary,
                                 g::kw_communicate, g::kw_about, g::kw_extern, g::kw_function, g::kw_exists, g::kw_forall>;

TEST_CASE("the reserved-word table agrees with the keyword rules", "[grammar]") {
    CHECK(g::reserved_words.size() == 46);
    for (auto word : g::reserved_words) {
        INFO(word);
        CHECK(match<keyword_rules>(std::string(word)) == ok);
        CHECK(match<g::reserved_word>(std::string(word)) == ok);
    }
    for (const char* word : {"at", "position", "wait", "idle", "delay", "agents", "Domain", "selfish", "_"}) {
        INFO(word);
        CHECK(match<g::reserved_word>(word) == no);
        CHECK(match<keyword_rules>(word) == no);
    }
}

// The keywords the error table suggests for a misspelt word (hatp_errors.hpp) are words of the table.
template <typename... Rules>
void check_keyword_suggestions() {
    for (const auto& words : {std::vector<std::string_view>(g::keyword_info<Rules>.begin(), g::keyword_info<Rules>.end())...})
        for (std::string_view word : words) {
            INFO(word);
            CHECK(hatp::lexicon::is_keyword(word));
        }
}

TEST_CASE("the error table's keyword suggestions are words of the language's table", "[grammar]") {
    check_keyword_suggestions<g::declaration, g::action_clause, g::task_item, g::problem_clause, g::communicate_clause,
                              g::vary, g::agent_kind, g::observability, g::observable_target, g::cost_kind,
                              g::extern_function, g::sweep_of, g::action_by, g::task_by, g::trigger_by,
                              g::trigger_when>();
    CHECK(g::keyword_info<g::declaration>.size() == hatp::lexicon::declaration_words.size());
}

TEST_CASE("the operator table agrees with the grammar's operator rules and the scanner", "[grammar]") {
    using binary_rules = pegtl::sor<g::or_operator, g::and_operator, g::comparison_operator, g::additive_operator,
                                    g::multiplicative_operator>;
    for (const auto& row : hatp::syntax::binary_operators) {
        INFO(row.spelling);
        CHECK(match<binary_rules>(std::string(row.spelling)) == ok);
        // the scanner keeps an operator whole, so an error names all of it
        const char* p = row.spelling.data();
        CHECK(hatp::lexical::token_end(p, p + row.spelling.size()) == p + row.spelling.size());
    }
    for (const auto& row : hatp::syntax::unary_operators) {
        INFO(row.spelling);
        CHECK(match<g::unary_operator>(std::string(row.spelling)) == ok);
    }
    CHECK(match<binary_rules>("=") == no);  // the error production is not an operator of the table
}

TEST_CASE("names: keywords are reserved, but only whole words", "[grammar]") {
    verify<g::name>({
        {"agents", ok},
        {"agent", no},
        {"_x1", ok},
        {"1x", no},
        {"at", ok},        // contextual: a keyword only after observable/inferable
        {"position", ok},
        {"wait", ok},
        {"idle", ok},
        {"delay", ok},
        {"selfish", ok},
        {"self", no},
        {"done_", ok},
    });
}

TEST_CASE("integer literals", "[grammar]") {
    verify<g::integer_literal>({
        {"0", ok},
        {"-12", ok},
        {"12a", no},
        {"- 1", no},
        {"99999999999999999999", ok},  // lexically an integer; its range is checked when lowering
    });
}

TEST_CASE("expressions", "[grammar]") {
    verify<g::expr>({
        {"a", ok},
        {"at(self) == p", ok},
        {"a == b and not c or d", ok},
        {"a + b * -c - -1 >= f(x, y)", ok},
        {"exists b : box (balls(b) > 0)", ok},
        {"forall b : box (balls(b) > 0)", ok},
        {"a = b", ok},  // the error production: reported by the parser, parsed as `==`
        {"a == b == c", no},  // comparisons do not chain
        {"(a", error},
        {"a +", error},
        {"not", error},
        {"f(a,)", error},
        {"exists b box (x)", error},
        {"true and", error},
    });
}

TEST_CASE("types and parameters", "[grammar]") {
    verify<g::type_ref>({{"place", ok}, {"place | agent", ok}, {"box|fire", ok}, {"place |", error}, {"place | 1", error}});
    verify<g::param_list>({{"()", ok}, {"(a: agent)", ok}, {"(a: agent, b : box)", ok}, {"(a agent)", error}, {"(a: agent,)", error}});
}

TEST_CASE("effects", "[grammar]") {
    verify<g::effect>({
        {"at(self) = p;", ok},
        {"balls(b) += 1;", ok},
        {"bucket -= 1;", ok},
        {"if a { x = 1; } else { x = 2; }", ok},
        {"if a { x = 1; }", ok},
        {"forall t : thing { x(t) = 0; }", ok},
        {"x == 1;", ok},  // the error production: reported, parsed as `=`
        {"x = 1", error},
        {"x 1;", error},
        {"if a x = 1;", error},
    });
}

TEST_CASE("simple declarations", "[grammar]") {
    verify<g::declaration>({
        {"domain cooking;", ok},
        {"domain ;", error},
        {"place kitchen, room;", ok},
        {"place kitchen room;", error},
        {"type box;", ok},
        {"object b1, b2 : box;", ok},
        {"object b1 box;", error},
        {"enum fire { off, on };", ok},
        {"enum fire { off, on }", error},
        {"agent robot controllable;", ok},
        {"agent human uncontrollable;", ok},
        {"agent robot;", error},
        {"agents x;", no},  // not a declaration keyword at all
        {"extern function dist(a: place, b: place) : int;", ok},
        {"extern dist() : int;", error},
        {"cost wait(human) 2;", ok},
        {"cost idle(robot) 0;", ok},
        {"cost delay(robot) 1;", ok},
        {"cost delay robot 1;", error},
        {"cost 1;", error},
        {"communicate robot -> human;", ok},
        {"communicate robot -> human", ok},
        {"communicate robot -> human { cost 3; about stove, salt_in_pot; }", ok},
        {"communicate robot human;", error},
    });
}

TEST_CASE("attributes", "[grammar]") {
    verify<g::attribute_decl>({
        {"attribute at(a: agent) : place observable position;", ok},
        {"attribute pasta_at : place | agent observable at pasta_at;", ok},
        {"attribute salt_in_pot : bool inferable at kitchen = false;", ok},
        {"attribute salt_in_pot : bool inferable = false;", ok},
        {"attribute balls(b: box) : int hidden = 0;", ok},
        {"attribute x : bool observable;", error},
        {"attribute x : bool;", error},
        {"attribute x bool hidden;", error},
        {"attribute x : bool hidden", error},
    });
}

TEST_CASE("actions, tasks and triggers", "[grammar]") {
    verify<g::action_decl>({
        {"action move(p: place) by robot, human { done at(self) == p; effect at(self) = p; }", ok},
        {"action a() by robot { }", ok},
        {"action a() by robot { pre true; effect { x = 1; y += 2; } cost 1; }", ok},
        {"action a by robot { }", error},
        {"action a() robot { }", error},
        {"action a() by robot { pre true; ", error},
    });
    verify<g::task_decl>({
        {"task cook() by robot { method default { a(); b(); } }", ok},
        {"task get() by human { done x; method here when y { } method walk { move(p); } }", ok},
        {"task t() by human { method { a(); } }", ok},  // the broken method is skipped by recovery
        {"task t() by human { method m { a(); }", error},
    });
    verify<g::trigger_decl>({
        {"trigger notice by human when stove == on and not salt { add(); }", ok},
        {"trigger notice by human { add(); }", error},
    });
}

TEST_CASE("problems and sweeps", "[grammar]") {
    verify<g::problem_decl>({
        {"problem p { init { at(robot) = kitchen; x = 1; } belief human { x = 2; } agenda robot { cook(); } first human; }", ok},
        {"problem p { }", ok},
        {"problem p { init { } ", error},
    });
    verify<g::sweep_decl>({
        {"sweep s of p { vary at(robot) : kitchen, room; vary belief human pasta_at : a, b; vary first : robot, human; }", ok},
        {"sweep s p { }", error},
    });
    verify<g::vary>({
        {"vary x : 1, 2;", ok},
        {"vary belief human x(b1) : true, false;", ok},
        {"vary first : robot;", ok},
        {"vary x 1, 2;", error},
        {"vary first robot;", error},
    });
}

TEST_CASE("whole files", "[grammar]") {
    verify<g::file>({
        {"", ok},
        {"\xEF\xBB\xBF" "domain d;\r\nplace a;\r\n", ok},
        {"// only a comment\n/* and a block */", ok},
        {"domain d; /* unterminated", ok},  // the parser reports it; the grammar reads to the end
        {"domain d;\nfoo bar;\nplace a;", ok},  // recovered at the declaration level
    });
}
