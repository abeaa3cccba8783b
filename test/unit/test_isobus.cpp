// ISOBUS frames as bytes, against vectors built by hand from the layouts of ISO 11783-7 and
// the task controller's process data (ISO 11783-7 and -10, docs/references.md).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "agri_machine_stack/guidance/isobus.hpp"

using namespace agri_machine_stack::guidance::isobus;

namespace {
CanFrame frame(uint32_t id, std::vector<uint8_t> data) { return CanFrame{id, std::move(data)}; }
}  // namespace

TEST(Isobus, Identifier) {
  // 3 << 26 | 0xFE48 << 8 | 0xF0.
  EXPECT_EQ(encodeId(3, kPgnWheelBasedSpeed, 0xF0), 0x0CFE48F0u);
  const CanId id = decodeId(0x0CFE48F0);
  EXPECT_EQ(id.priority, 3);
  EXPECT_EQ(id.pgn, 65096u);
  EXPECT_EQ(id.source_address, 0xF0);
  EXPECT_FALSE(id.destination.has_value());
  // Process data is PDU1: the PGN's low byte is the destination (the task controller, F7).
  EXPECT_EQ(encodeId(3, kPgnProcessData, 0x80, 0xF7), 0x0CCBF780u);
  const CanId pd = decodeId(0x0CCBF780);
  EXPECT_EQ(pd.pgn, 0xCB00u);
  EXPECT_EQ(*pd.destination, 0xF7);
  EXPECT_THROW(encodeId(8, kPgnRearPto, 0), std::invalid_argument);
}

TEST(Isobus, WheelAndGroundBasedSpeed) {
  // 2.500 m/s = 2500 = 0x09C4; 1234.567 m = 1234567 = 0x0012D687; byte 7 bits 0-1 = 01
  // (forward), the rest 1s: 0xFD.
  const SpeedDistance w =
      decodeSpeedDistance(frame(0x0CFE48F0, {0xC4, 0x09, 0x87, 0xD6, 0x12, 0x00, 0xFF, 0xFD}));
  EXPECT_NEAR(*w.speed_mps, 2.5, 1e-12);
  EXPECT_NEAR(*w.distance_m, 1234.567, 1e-9);
  EXPECT_EQ(w.direction, "forward");
  const SpeedDistance g =
      decodeSpeedDistance(frame(0x0CFE49F0, {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFC}));
  EXPECT_FALSE(g.speed_mps.has_value());  // 0xFFFF: not available
  EXPECT_FALSE(g.distance_m.has_value());
  EXPECT_EQ(g.direction, "reverse");
}

TEST(Isobus, RearHitchAndPto) {
  // Position 125 * 0.4 = 50 %; in work (bits 6-7 of byte 1 = 01: 0x7F); lower-link force
  // 150 * 0.8 - 100 = 20 %; draft (30800 = 0x7850) * 10 - 320000 = -12000 N.
  const RearHitch h =
      decodeRearHitch(frame(0x0CFE45F0, {125, 0x7F, 150, 0x50, 0x78, 0xFF, 0xFF, 0xFF}));
  EXPECT_NEAR(*h.position_percent, 50.0, 1e-12);
  EXPECT_EQ(h.in_work, "in work");
  EXPECT_NEAR(*h.lower_link_force_percent, 20.0, 1e-12);
  EXPECT_NEAR(*h.draft_n, -12000.0, 1e-9);
  // 540 r/min = 4320 * 0.125 = 0x10E0; byte 4: engaged 01 in bits 6-7, 540 mode 00 in bits 4-5.
  const RearPto p =
      decodeRearPto(frame(0x0CFE43F0, {0xE0, 0x10, 0xE0, 0x10, 0x4F, 0xFF, 0xFF, 0xFF}));
  EXPECT_NEAR(*p.speed_rpm, 540.0, 1e-12);
  EXPECT_NEAR(*p.set_point_rpm, 540.0, 1e-12);
  EXPECT_EQ(p.engaged, "engaged");
  EXPECT_EQ(p.mode, "540");
}

TEST(Isobus, DecodersRefuseAnotherPgnOrLength) {
  EXPECT_THROW(decodeRearHitch(frame(0x0CFE48F0, std::vector<uint8_t>(8, 0))),
               std::invalid_argument);
  EXPECT_THROW(decodeSpeedDistance(frame(0x0CFE48F0, {0, 0, 0})), std::invalid_argument);
  EXPECT_THROW(decodeSpeedDistance(frame(0x0CFE43F0, std::vector<uint8_t>(8, 0))),
               std::invalid_argument);
}

TEST(Isobus, MachineSelectedSpeedCommand) {
  // 1.09 m/s = 1090 = 0x0442; limit 2.0 m/s = 2000 = 0x07D0; direction forward in bits 0-1.
  EXPECT_EQ(machineSelectedSpeedCommand(1.09, 2.0, true),
            (std::array<uint8_t, 8>{0x42, 0x04, 0xD0, 0x07, 0xFF, 0xFF, 0xFF, 0xFD}));
  EXPECT_EQ(machineSelectedSpeedCommand(0.0, 0.0, false)[7], 0xFC);
  // 3 << 26 | 0xFD43 << 8 | 0x80, read back.
  const SpeedCommand c = decodeMachineSelectedSpeedCommand(
      frame(0x0CFD4380, {0x42, 0x04, 0xD0, 0x07, 0xFF, 0xFF, 0xFF, 0xFD}));
  EXPECT_NEAR(*c.speed_mps, 1.09, 1e-12);
  EXPECT_NEAR(*c.limit_mps, 2.0, 1e-12);
  EXPECT_EQ(c.direction, "forward");
  EXPECT_THROW(machineSelectedSpeedCommand(-0.1, 1.0, true), std::invalid_argument);
  EXPECT_THROW(machineSelectedSpeedCommand(std::nan(""), 1.0, true), std::invalid_argument);
}

TEST(Isobus, ProcessDataAndDdiUnits) {
  // Element 1, DDI 466 (0x01D2), -2500 (-2.5 deg) = 0xFFFFF63C; byte 0 = command 3 | element
  // low nibble << 4.
  EXPECT_EQ(processDataValue(1, kDdiRelativeConnectorAngle, -2500),
            (std::array<uint8_t, 8>{0x13, 0x00, 0xD2, 0x01, 0x3C, 0xF6, 0xFF, 0xFF}));
  const ProcessData d = decodeProcessData({0x13, 0x00, 0xD2, 0x01, 0x3C, 0xF6, 0xFF, 0xFF});
  EXPECT_EQ(d.command, 3);
  EXPECT_EQ(d.element, 1);
  EXPECT_EQ(d.ddi, 466);
  EXPECT_EQ(d.value, -2500);
  EXPECT_EQ(ddiValue(kDdiRelativeConnectorAngle, -2.5), -2500);
  EXPECT_EQ(ddiValue(kDdiActualSpeed, 1.09), 1090);       // mm/s
  EXPECT_EQ(ddiValue(kDdiSingulation, 93.5), 935000);     // ppm
  EXPECT_EQ(ddiValue(kDdiSpacingCv, 22.3), 223000);       // ppm
  EXPECT_EQ(ddiValue(kDdiSpacingDeviation, 0.0123), 12);  // mm
  EXPECT_EQ(ddiValue(kDdiPtoSpeed, 540.0), 5400000);      // 0.0001 r/min
  EXPECT_THROW(ddiValue(12, 1.0), std::invalid_argument);
  EXPECT_THROW(ddiValue(kDdiActualSpeed, std::nan("")), std::invalid_argument);
  EXPECT_THROW(ddiValue(kDdiPtoSpeed, 1e6), std::invalid_argument);
}

TEST(Isobus, CondensedWorkState) {
  // Sections 1 on (01), 2 off (00), 3 on (01), 4-16 not installed (11): low byte 0b11010001.
  EXPECT_EQ(static_cast<uint32_t>(condensedWorkState({true, false, true})), 0xFFFFFFD1u);
  EXPECT_EQ(condensedWorkState(std::vector<bool>(16, false)), 0);
  EXPECT_THROW(condensedWorkState(std::vector<bool>(17, true)), std::invalid_argument);
}

TEST(Isobus, CandumpLines) {
  const CandumpLine l = parseCandumpLine("(1700000000.250000) can0 0CFE48F0#C40987D61200FFFD\n");
  EXPECT_DOUBLE_EQ(l.time_s, 1700000000.25);
  EXPECT_EQ(l.interface, "can0");
  EXPECT_EQ(l.frame.id, 0x0CFE48F0u);
  EXPECT_EQ(l.frame.data.size(), 8u);
  EXPECT_EQ(l.frame.data[0], 0xC4);
  EXPECT_THROW(parseFrameText("0CFE48F0"), std::invalid_argument);
  EXPECT_THROW(parseFrameText("CFE48F0#00"), std::invalid_argument);
  EXPECT_THROW(parseFrameText("0CFE48F0#0"), std::invalid_argument);
  EXPECT_THROW(parseFrameText("0CFE48F0#ZZ"), std::invalid_argument);
  EXPECT_THROW(parseFrameText("0CFE48F0#000000000000000000"), std::invalid_argument);
  EXPECT_THROW(parseFrameText("FFFFFFFF#00"), std::invalid_argument);
  EXPECT_THROW(parseCandumpLine("can0 0CFE48F0#00"), std::invalid_argument);
  EXPECT_THROW(parseCandumpLine("(abc) can0 0CFE48F0#00"), std::invalid_argument);
}

TEST(Isobus, RandomFramesDecodeOrSayWhy) {
  // Any 8 bytes decode (every value is in range or "not available"); any other length is
  // refused with std::invalid_argument, never a crash.
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 255), len(0, 8);
  const uint32_t ids[] = {0x0CFE48F0, 0x0CFE49F0, 0x0CFE45F0, 0x0CFE43F0};
  for (int k = 0; k < 20000; ++k) {
    CanFrame f{ids[k % 4], std::vector<uint8_t>(static_cast<size_t>(len(rng)))};
    for (auto& b : f.data) b = static_cast<uint8_t>(byte(rng));
    auto decode = [&] {
      if (k % 4 < 2) {
        const SpeedDistance s = decodeSpeedDistance(f);
        if (s.speed_mps) {
          EXPECT_LE(*s.speed_mps, 64.255);
        }
      } else if (k % 4 == 2) {
        decodeRearHitch(f);
      } else {
        decodeRearPto(f);
      }
    };
    if (f.data.size() == 8) {
      EXPECT_NO_THROW(decode());
    } else {
      EXPECT_THROW(decode(), std::invalid_argument);
    }
  }
}
