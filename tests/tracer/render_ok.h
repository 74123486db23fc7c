#pragma once
// The tracer tests' render call: render() on two threads unless told, the term images when
// `terms`, and the test fails when it does not succeed or reports an error.
#include <gtest/gtest.h>

#include "core/diag.h"
#include "scene/scene.h"
#include "tracer/render.h"

namespace p3ds {

inline RenderResult renderOk(const Scene& s, bool terms, int threads = 2) {
  RenderOptions opt;
  opt.terms = terms;
  opt.threads = threads;
  RenderResult r;
  Diagnostics diag;
  EXPECT_TRUE(render(s, opt, r, diag));
  EXPECT_FALSE(diag.hasErrors());
  return r;
}

}  // namespace p3ds
