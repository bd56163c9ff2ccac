#pragma once
// For the name-table tests of each part: every name of a core::NameTable reads to its value and
// back, and an unknown name is refused listing the valid ones (no catch-all arm).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "core/name_table.hpp"
#include "core/strings.hpp"

namespace seiche::test {

template <class Enum>
void expect_round_trip(const core::NameTable<Enum>& table) {
  ASSERT_FALSE(table.names().empty());
  for (const std::string& name : table.names()) EXPECT_EQ(table.name(table.value(name)), name);
  try {
    table.value("no_such_name");
    FAIL() << "an unknown name was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("valid: " + core::join(table.names())), std::string::npos)
        << e.what();
  }
}

}  // namespace seiche::test
