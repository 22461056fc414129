#include <gtest/gtest.h>

#include "intervote/domain.hpp"

TEST(Smoke, DomainFindsComponents) {
  intervote::Domain d({{"speed", 0, 3, false}, {"heading", 0, 360, true}});
  EXPECT_EQ(d.find("heading"), 1u);
}
