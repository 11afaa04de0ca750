// What a malformed scene is told: the message parse_scene throws, and the check that it names where and what.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "io/scene_file.h"
#include "math/error.h"

namespace fpk::test {

// The one-line message parse_scene(text, name) throws, or "" when the scene parses.
inline std::string scene_error(const std::string& text, const std::string& name) {
  try {
    parse_scene(text, name);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// The message must start with where ("NAME:LINE: key 'KEY'") and contain what, on one line.
inline void expect_scene_error(const std::string& text, const std::string& name, const std::string& where,
                               const std::string& what) {
  const std::string e = scene_error(text, name);
  EXPECT_EQ(e.rfind(where, 0), 0u) << "message '" << e << "' should start with '" << where << "'";
  EXPECT_NE(e.find(what), std::string::npos) << "message '" << e << "' should contain '" << what << "'";
  EXPECT_EQ(e.find('\n'), std::string::npos) << "message '" << e << "' should be one line";
}

}  // namespace fpk::test
