// The embedding API around a loaded domain: host functions registered with and without a
// signature, constants by name, problems and sweeps listed, several domains at once.
#include <hatp/hatp.hpp>

#include <catch2/catch.hpp>

#include <stdexcept>
#include <thread>

namespace {

const char* domain_text = R"(domain hosted;
place kitchen, room;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position;
extern function distance(a: place, b: place) : int;
action go(p: place) by robot { pre distance(at(self), p) < 3; done at(self) == p; effect at(self) = p; }
task t() by robot { method m { go(room); } }
problem p { init { at(robot) = kitchen; at(human) = room; } agenda robot { t(); } }
sweep s of p { vary at(robot) : kitchen, room; }
)";

} // namespace

TEST_CASE("host functions are checked against their declaration", "[embedding]") {
    auto r = hatp::load_string(domain_text);
    REQUIRE(r.domain);
    auto& d = *r.domain;
    CHECK(d.problems() == std::vector<std::string>{"p"});
    CHECK(d.sweeps() == std::vector<std::string>{"s"});
    CHECK(d.register_function("nowhere", [](const std::vector<std::int64_t>&) { return 0; }).find("no `extern function nowhere`") == 0);
    CHECK(d.register_function("distance", {"place"}, "int", [](const std::vector<std::int64_t>&) { return 0; }).find("2 parameters") != std::string::npos);
    CHECK(d.register_function("distance", {"place", "agent"}, "int", [](const std::vector<std::int64_t>&) { return 0; }).find("parameter 2") == 0);
    CHECK(d.register_function("distance", {"place", "place"}, "bool", [](const std::vector<std::int64_t>&) { return 0; }).find("returns `int`") != std::string::npos);
    auto kitchen = d.constant_id("kitchen");
    REQUIRE(kitchen);
    CHECK_FALSE(d.constant_id("garden"));
    CHECK(d.register_function("distance", {"place", "place"}, "int",
                              [](const std::vector<std::int64_t>& args) { return args[0] == args[1] ? 0 : 1; }) == "");
    auto policy = d.plan("p");
    CHECK(policy.status == hatp::PlanStatus::solved);
}

TEST_CASE("a missing host function ends the branch with ERROR", "[embedding]") {
    auto r = hatp::load_string(domain_text);
    REQUIRE(r.domain);
    auto policy = r.domain->plan("p");
    CHECK(policy.status == hatp::PlanStatus::unsolved);
    REQUIRE(policy.failure);
    CHECK(policy.failure->kind == hatp::FailureKind::error);
}

TEST_CASE("a host function that throws ends the branch with ERROR and its message", "[embedding]") {
    auto r = hatp::load_string(domain_text);
    REQUIRE(r.domain);
    CHECK(r.domain->register_function("distance", [](const std::vector<std::int64_t>&) -> std::int64_t {
        throw std::runtime_error("sensor offline");
    }) == "");
    auto policy = r.domain->plan("p");
    CHECK(policy.status == hatp::PlanStatus::unsolved);
    REQUIRE(policy.failure);
    CHECK(policy.failure->kind == hatp::FailureKind::error);
    CHECK(policy.failure->message.find("extern function `distance` failed: sensor offline") == 0);
}

TEST_CASE("extern function signatures and constant names are listed", "[embedding]") {
    auto r = hatp::load_string(domain_text);
    REQUIRE(r.domain);
    const auto functions = r.domain->extern_functions();
    REQUIRE(functions.size() == 1);
    CHECK(functions[0].name == "distance");
    CHECK(functions[0].parameter_names == std::vector<std::string>{"a", "b"});
    CHECK(functions[0].parameter_types == std::vector<std::string>{"place", "place"});
    CHECK(functions[0].result_type == "int");
    const auto room = r.domain->constant_id("room");
    REQUIRE(room);
    CHECK(r.domain->constant_name(*room) == "room");
    CHECK_FALSE(r.domain->constant_name(-1));
    CHECK_FALSE(r.domain->constant_name(1000000));
}

TEST_CASE("several domains plan at once from different threads", "[embedding]") {
    auto a = hatp::load_file(HATP_SOURCE_DIR "/examples/cooking.hatp");
    auto b = hatp::load_file(HATP_SOURCE_DIR "/examples/box.hatp");
    REQUIRE(a.domain);
    REQUIRE(b.domain);
    hatp::Policy pa, pb, pa2;
    std::thread t1([&] { pa = a.domain->plan("scenario_b"); });
    std::thread t2([&] { pb = b.domain->plan("base"); });
    std::thread t3([&] { pa2 = a.domain->plan("scenario_b"); });
    t1.join();
    t2.join();
    t3.join();
    CHECK(pa.status == hatp::PlanStatus::solved);
    CHECK(pb.status == hatp::PlanStatus::solved);
    CHECK(pa.plans() == pa2.plans());
}

TEST_CASE("a missing file or a directory is unreadable, with a message naming it", "[embedding]") {
    auto missing = hatp::load_file(HATP_SOURCE_DIR "/examples/nothing-here.hatp");
    CHECK(missing.unreadable);
    CHECK(missing.io_error.find("nothing-here.hatp") != std::string::npos);
    auto directory = hatp::load_file(HATP_SOURCE_DIR "/examples");
    CHECK(directory.unreadable);
    CHECK(directory.io_error.find("directory") != std::string::npos);
    CHECK_FALSE(directory.domain);
}
