#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "agri_machine_stack/doe/designs.hpp"

using namespace agri_machine_stack::doe;

TEST(Designs, BoxBehnkenThreeFactorsIsTheSpecTable) {
  const Design d = boxBehnken(3, 5);
  ASSERT_EQ(d.coded.rows(), 17);
  // Spec 6, runs 1-12 in order.
  const double spec[12][3] = {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {1, 1, 0},
                              {-1, 0, -1}, {1, 0, -1}, {-1, 0, 1}, {1, 0, 1},
                              {0, -1, -1}, {0, 1, -1}, {0, -1, 1}, {0, 1, 1}};
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_EQ(d.coded(i, j), spec[i][j]) << i << "," << j;
  }
  for (int i = 12; i < 17; ++i) EXPECT_EQ(d.coded.row(i).norm(), 0.0);
  EXPECT_EQ(boxBehnken(4, 3).coded.rows(), 27);
  EXPECT_EQ(boxBehnken(5, 6).coded.rows(), 46);
  EXPECT_THROW(boxBehnken(2, 1), DoeError);
}

TEST(Designs, CentralCompositeAlphas) {
  const Design r = centralComposite(2, CcdAlpha::kRotatable, 0, false, 8);
  EXPECT_EQ(r.coded.rows(), 16);  // PLOW: 16 runs, 8 centre points, alpha 1.414
  EXPECT_NEAR(r.coded.maxCoeff(), std::sqrt(2.0), 1e-12);
  const Design c5 = centralComposite(5, CcdAlpha::kGiven, 2.0, true, 10);
  EXPECT_EQ(c5.coded.rows(), 36);  // CULT: 16 + 10 + 10 = 36 runs, gamma = 2
  EXPECT_NEAR(c5.coded.maxCoeff(), 2.0, 1e-12);
  // Half fraction: the last column is the product of the others (E = ABCD).
  for (int i = 0; i < 16; ++i) {
    EXPECT_EQ(c5.coded(i, 4), c5.coded(i, 0) * c5.coded(i, 1) * c5.coded(i, 2) * c5.coded(i, 3));
  }
  EXPECT_NEAR(centralComposite(3, CcdAlpha::kRotatable, 0, false, 0).coded.maxCoeff(),
              std::pow(8.0, 0.25), 1e-12);
  EXPECT_EQ(centralComposite(3, CcdAlpha::kFaceCentred, 0, false, 0).coded.maxCoeff(), 1.0);
}

TEST(Designs, OrthogonalArraysAreBalancedAndOrthogonal) {
  for (const char* name : {"L9", "L27"}) {
    const Design d = orthogonalArray(name);
    const int n = static_cast<int>(d.coded.rows());
    for (int a = 0; a < d.coded.cols(); ++a) {
      for (int b = a + 1; b < d.coded.cols(); ++b) {
        std::map<std::pair<int, int>, int> pairs;
        for (int i = 0; i < n; ++i) pairs[{int(d.coded(i, a)), int(d.coded(i, b))}]++;
        ASSERT_EQ(pairs.size(), 9u) << name << " " << a << " " << b;
        for (const auto& kv : pairs) EXPECT_EQ(kv.second, n / 9);
      }
    }
  }
  EXPECT_EQ(orthogonalArray("L27").coded.cols(), 13);
  EXPECT_EQ(oaInteractionColumns("L27", 1, 2), (std::vector<int>{3, 4}));
  EXPECT_EQ(oaInteractionColumns("L27", 2, 5), (std::vector<int>{8, 11}));
  EXPECT_EQ(oaInteractionColumns("L9", 1, 2), (std::vector<int>{3, 4}));
  EXPECT_THROW(orthogonalArray("L18"), DoeError);
}

TEST(Designs, CodingAndSeededOrder) {
  const auto f = parseFactors("speed=0.9:1.5,rpm=180:300");
  EXPECT_NEAR(f[0].toReal(-1), 0.9, 1e-12);
  EXPECT_NEAR(f[1].toReal(0.6917), 281.5, 0.01);
  EXPECT_NEAR(f[0].toCoded(1.09), -0.36667, 1e-5);
  Design a = fullFactorial(3, 3), b = fullFactorial(3, 3);
  EXPECT_EQ(a.coded.rows(), 27);
  randomiseOrder(a, 42);
  randomiseOrder(b, 42);
  EXPECT_EQ(a.order, b.order);
  std::set<int> all(a.order.begin(), a.order.end());
  EXPECT_EQ(all.size(), 27u);
  EXPECT_THROW(parseFactors("speed=1.5:0.9"), DoeError);
  EXPECT_THROW(parseFactors("speed"), DoeError);
}
