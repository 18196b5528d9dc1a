#include "core/registry.hpp"

#include <gtest/gtest.h>

namespace mvp {
namespace {

struct Shape {
  virtual ~Shape() = default;
  virtual int corners() const = 0;
};
struct Triangle : Shape {
  int corners() const override { return 3; }
};
struct Square : Shape {
  int corners() const override { return 4; }
};

MVP_REGISTER(Shape, Triangle, "triangle", "shape");
MVP_REGISTER(Shape, Square, "square", "shape");

TEST(Registry, CreatesRegisteredTypesByName) {
  auto& registry = Registry<Shape>::instance();
  EXPECT_EQ(registry.create("triangle", "shape")->corners(), 3);
  EXPECT_EQ(registry.create("square", "shape")->corners(), 4);
  EXPECT_EQ(registry.list(), (std::vector<std::string>{"square", "triangle"}));
}

TEST(Registry, UnknownNameListsWhatExists) {
  try {
    Registry<Shape>::instance().create("circle", "shape");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown shape type 'circle'; known: square, triangle"), std::string::npos)
        << e.what();
  }
}

TEST(Registry, DuplicateNameIsAnError) {
  EXPECT_THROW(Registry<Shape>::instance().add("square", [] { return std::make_unique<Square>(); }, "shape"), Error);
}

}  // namespace
}  // namespace mvp
