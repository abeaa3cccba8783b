#include <gtest/gtest.h>

#include "agri_machine_stack/doe/model_terms.hpp"

using namespace agri_machine_stack::doe;

TEST(ModelTerms, StandardQuadraticOfThreeFactors) {
  const auto t = standardTerms(3, ModelKind::kQuadratic);
  ASSERT_EQ(t.size(), 10u);
  const std::vector<std::string> f{"x1", "x2", "x3"};
  EXPECT_EQ(t[0].name(f), "intercept");
  EXPECT_EQ(t[4].name(f), "x1*x2");
  EXPECT_EQ(t[9].name(f), "x3^2");
  const double x[3] = {2, 3, 5};
  EXPECT_EQ(t[4].evaluate(x), 6.0);
  EXPECT_EQ(t[9].evaluate(x), 25.0);
  EXPECT_TRUE(t[4].contains(t[1]));
  EXPECT_FALSE(t[4].contains(t[3]));
}

TEST(ModelTerms, ParseAndErrors) {
  const std::vector<std::string> f{"a", "b"};
  const auto t = parseTerms("a,b,a*b,a^2", f);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_TRUE(t[0].isIntercept());
  EXPECT_EQ(t[3].name(f), "a*b");
  EXPECT_EQ(parseTerms("-intercept,a", f).size(), 1u);
  EXPECT_EQ(parseTerms("a,intercept", f)[1].isIntercept(), true);
  EXPECT_THROW(parseTerms("a,c", f), DoeError);
  EXPECT_THROW(parseTerms("a,a", f), DoeError);
  EXPECT_THROW(parseTerms("a^x", f), DoeError);
  EXPECT_THROW(parseModelKind("cubic"), DoeError);
}
