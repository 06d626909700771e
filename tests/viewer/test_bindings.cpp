// The viewer's key and mouse bindings (src/viewer/session/bindings.hpp), the one table the key
// handling, the script's key names, the help overlay and --help read: every command has a key,
// no key chord does two things, every name is found and presses its own binding, and the help
// has one line per binding in the table's order.
#include "viewer/session/bindings.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace hymesh::viewer;

TEST_CASE("every key binding is found by its name and presses itself", "[bindings]") {
  std::set<std::string> names;
  std::set<std::pair<int, bool>> chords;
  for (const KeyBinding& b : key_bindings()) {
    INFO(b.name);
    CHECK(names.insert(b.name).second);
    REQUIRE_FALSE(b.keys.empty());
    for (int k : b.keys) CHECK(chords.insert({k, b.shift_required}).second);
    const auto chord = find_key_chord(b.name);
    REQUIRE(chord);
    CHECK(binding_of(*chord) == &b);
    CHECK(std::string(b.what).size() > 3);
    const auto shifted = find_key_chord(std::string("Shift+") + b.name);
    REQUIRE(shifted);
    CHECK(shifted->shift);
  }
  CHECK_FALSE(find_key_chord("Wobble"));
  CHECK_FALSE(find_key_chord("Shift+"));
}

TEST_CASE("every key command has a binding, and F1 and ? both open the help", "[bindings]") {
  for (int c = 0; c <= int(kLastKeyCommand); ++c) {
    INFO("command " << c);
    int bound = 0;
    for (const KeyBinding& b : key_bindings()) bound += int(b.command) == c;
    CHECK(bound >= 1);
  }
  CHECK(binding_of(*find_key_chord("F1"))->command == KeyCommand::Help);
  CHECK(binding_of(*find_key_chord("Question"))->command == KeyCommand::Help);
  CHECK(binding_of(*find_key_chord("O"))->command == KeyCommand::Follow);
  bool follow_listed = false;
  for (const auto& [keys, what] : binding_help()) follow_listed |= keys.rfind("O", 0) == 0 && what.find("follow the current operation") == 0;
  CHECK(follow_listed);
  // '/' without Shift is not '?'.
  KeyChord slash = *find_key_chord("Question");
  slash.shift = false;
  CHECK(binding_of(slash) == nullptr);
}

TEST_CASE("the help lists every key binding then every mouse binding, in the table's order", "[bindings]") {
  const auto help = binding_help();
  REQUIRE(help.size() == key_bindings().size() + mouse_bindings().size());
  for (size_t i = 0; i < key_bindings().size(); ++i) {
    const KeyBinding& b = key_bindings()[i];
    CHECK(help[i].first == (b.shown ? b.shown : b.name));
    CHECK(help[i].second == b.what);
  }
  for (size_t i = 0; i < mouse_bindings().size(); ++i) {
    CHECK(help[key_bindings().size() + i].first == mouse_bindings()[i].gesture);
    CHECK(help[key_bindings().size() + i].second == mouse_bindings()[i].what);
  }
  CHECK(key_name_list().find("F1") != std::string::npos);
}
