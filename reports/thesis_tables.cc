#include "reports/thesis_tables.h"

namespace ringtire::thesis {

const std::vector<Table32Row>& table_3_2() {
  using A = std::array<double, 4>;
  static const std::vector<Table32Row> rows = {
      {0, 0, A{285.94, 285.94, 385.02, 385.02}},   {0, 1, A{529.92, 529.92, 597.83, 597.83}},
      {0, 2, A{663.10, 663.10, 663.10, 663.10}},   {0, 3, A{763.47, 763.47, 763.47, 763.47}},
      {0, 4, A{871.34, 871.34, 871.34, 871.34}},   {50, 0, A{285.94, 285.94, 385.02, 385.02}},
      {50, 1, A{579.92, 479.92, 647.83, 547.83}},  {50, 2, A{705.81, 625.81, 705.81, 625.81}},
      {50, 3, A{802.85, 742.85, 802.85, 742.85}},  {50, 4, A{912.56, 865.50, 912.56, 865.50}},
      {100, 0, A{285.94, 285.94, 385.02, 385.02}}, {100, 1, A{629.92, 429.92, 697.83, 497.83}},
      {100, 2, A{753.87, 593.87, 753.87, 593.87}}, {100, 3, A{860.31, 740.31, 860.31, 740.31}},
      {100, 4, A{987.17, 893.05, 987.17, 893.05}}, {150, 0, std::nullopt},
      {150, 1, std::nullopt},                      {150, 2, std::nullopt},
      {150, 3, std::nullopt},                      {150, 4, std::nullopt},
      {200, 0, std::nullopt},                      {200, 1, std::nullopt},
      {200, 2, std::nullopt},                      {200, 3, std::nullopt},
      {200, 4, std::nullopt},
  };
  return rows;
}

const std::vector<Table81Row>& table_8_1() {
  static const std::vector<Table81Row> rows = {
      {0, 69, 97, 143},    {1, 89, 97, 124},    {2, 112, 112, 112}, {3, 134, 134, 134},
      {4, 159, 159, 159}, {5, 186, 186, 186}, {6, 216, 216, 216},
  };
  return rows;
}

Table83 table_8_3() { return {1.571, 1.156e6, 4.699e5}; }

const std::vector<Table84Row>& table_8_4() {
  static const std::vector<Table84Row> rows = {
      {0, 69, std::nullopt, std::nullopt}, {1, 89, 90.8, 2.02},  {2, 112, 112.3, 0.27},
      {3, 134, 134.0, 0.00},               {4, 159, 158.6, 0.25}, {5, 186, std::nullopt, std::nullopt},
      {6, 216, std::nullopt, std::nullopt},
  };
  return rows;
}

}  // namespace ringtire::thesis
