// SPDX-License-Identifier: MIT
#include "scene/NumberText.h"

#include <gtest/gtest.h>

using osgPov::scene::parseNumber;

TEST(NumberText, ReadsEveryFormTheLanguageWrites)
{
    double v = 0.0;
    ASSERT_TRUE(parseNumber("12", v));
    EXPECT_EQ(v, 12.0);
    ASSERT_TRUE(parseNumber("1.", v));
    EXPECT_EQ(v, 1.0);
    ASSERT_TRUE(parseNumber(".5", v));
    EXPECT_EQ(v, 0.5);
    ASSERT_TRUE(parseNumber("2.5E-2", v));
    EXPECT_DOUBLE_EQ(v, 0.025);
    ASSERT_TRUE(parseNumber("-3e2", v));
    EXPECT_EQ(v, -300.0);
}

TEST(NumberText, RejectsAnythingBesideTheNumber)
{
    double v = 0.0;
    EXPECT_FALSE(parseNumber("", v));
    EXPECT_FALSE(parseNumber("12x", v));
    EXPECT_FALSE(parseNumber("1,5", v));
    EXPECT_FALSE(parseNumber("abc", v));
    EXPECT_FALSE(parseNumber("1 2", v));
}
