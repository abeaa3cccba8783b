// AgOpenGPS frames against byte vectors built by hand from the frame layouts
// (AgOpenGPS' PGN.md, docs/references.md): each CRC below is the
// sum of SRC, PGN, LEN and the data, worked out in the comment beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "agri_machine_stack/guidance/aog_frame.hpp"

using namespace agri_machine_stack::guidance;

namespace {

constexpr double kPi = 3.14159265358979323846;

AogFrame parsed(const std::vector<uint8_t>& bytes) {
  const FrameParse p = parseFrame(bytes);
  EXPECT_EQ(p.error, FrameError::kNone) << p.detail;
  return p.frame;
}

// PGN 254: 8.5 km/h (85 = 55 00), autosteer on, steer set point 3.25 deg to the LEFT (AOG:
// -325 = BB FE), cross-track error -130 mm -> 127 + trunc(-6.5) = 121 (0x79), sections 1
// and 3 (0x05) and 16 (0x80). CRC: 127+254+8+85+0+1+187+254+121+5+128 = 1170 = 4*256+146.
const std::vector<uint8_t> kSteer{0x80, 0x81, 0x7F, 0xFE, 0x08, 0x55, 0x00,
                                  0x01, 0xBB, 0xFE, 0x79, 0x05, 0x80, 146};

}  // namespace

TEST(AogFrame, SteerDataInSiAndRep103) {
  const SteerData s = decodeSteerData(parsed(kSteer));
  EXPECT_NEAR(s.speed_mps, 8.5 / 3.6, 1e-12);
  EXPECT_TRUE(s.autosteer_on);
  EXPECT_NEAR(s.steer_angle_rad, 3.25 * kPi / 180.0, 1e-12);  // left is positive in REP-103
  ASSERT_TRUE(s.cross_track_error_m.has_value());
  EXPECT_NEAR(*s.cross_track_error_m, -0.12, 1e-12);  // 6 units of 20 mm
  EXPECT_TRUE(s.sections[0]);
  EXPECT_FALSE(s.sections[1]);
  EXPECT_TRUE(s.sections[2]);
  EXPECT_FALSE(s.sections[14]);
  EXPECT_TRUE(s.sections[15]);
}

TEST(AogFrame, SteerToTheRightIsNegativeAndNoLineIsNoError) {
  // Steer 10.00 deg right = +1000 = E8 03; XTE byte 255 (no line); autosteer off.
  // CRC: 127+254+8+0+0+0+232+3+255+0+0 = 879 = 3*256+111.
  const SteerData s = decodeSteerData(
      parsed({0x80, 0x81, 0x7F, 0xFE, 0x08, 0x00, 0x00, 0x00, 0xE8, 0x03, 0xFF, 0x00, 0x00, 111}));
  EXPECT_NEAR(s.steer_angle_rad, -10.0 * kPi / 180.0, 1e-12);
  EXPECT_FALSE(s.cross_track_error_m.has_value());
  EXPECT_FALSE(s.autosteer_on);
  EXPECT_EQ(s.speed_mps, 0.0);
}

TEST(AogFrame, MachineDataLiftAndSections) {
  // 12.3 km/h (0x7B), raise (2), sections 1-8 on. CRC: 127+239+8+0+123+2+0+0+0+0+255+0 = 754
  // = 2*256+242.
  const MachineData m = decodeMachineData(
      parsed({0x80, 0x81, 0x7F, 0xEF, 0x08, 0x00, 0x7B, 0x02, 0x00, 0x00, 0x00, 0xFF, 0x00, 242}));
  EXPECT_NEAR(m.speed_mps, 12.3 / 3.6, 1e-12);
  EXPECT_EQ(m.lift, HydraulicLift::kRaise);
  EXPECT_EQ(hydraulicLiftName(m.lift), "raise");
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(m.sections[i]) << i;
  for (int i = 8; i < 16; ++i) EXPECT_FALSE(m.sections[i]) << i;
  EXPECT_FALSE(m.geofence_stop);
}

TEST(AogFrame, SixtyFourSections) {
  // Sections 1, 10 (byte 6 bit 1) and 64 (byte 12 bit 7); tool speeds 5.0 and 7.0 km/h.
  // CRC: 127+229+10+1+2+0+0+0+0+0+128+50+70 = 617 = 2*256+105.
  const Sections64 s = decodeSections64(parsed(
      {0x80, 0x81, 0x7F, 0xE5, 0x0A, 0x01, 0x02, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 50, 70, 105}));
  EXPECT_TRUE(s.sections[0]);
  EXPECT_TRUE(s.sections[9]);
  EXPECT_TRUE(s.sections[63]);
  int on = 0;
  for (bool b : s.sections) on += b ? 1 : 0;
  EXPECT_EQ(on, 3);
  EXPECT_NEAR(s.left_tool_speed_mps, 5.0 / 3.6, 1e-12);
  EXPECT_NEAR(s.right_tool_speed_mps, 7.0 / 3.6, 1e-12);
}

TEST(AogFrame, CorrectedPositionBearingToEnuYaw) {
  // Doubles by hand: 120.5 = 0x405E200000000000, 32.0 = 0x4040000000000000, 225.0 (south
  // west) = 0x406C200000000000, little-endian. CRC: 127+100+24 + (0x20+0x5E+0x40) + (0x40+0x40)
  // + (0x20+0x6C+0x40) = 251+190+128+204 = 773 = 3*256+5.
  const AogFrame f = parsed({0x80, 0x81, 0x7F, 0x64, 0x18, 0, 0, 0, 0, 0, 0x20, 0x5E, 0x40, 0, 0, 0,
                             0,    0,    0,    0x40, 0x40, 0, 0, 0, 0, 0, 0x20, 0x6C, 0x40, 5});
  const CorrectedPosition p = decodeCorrectedPosition(f);
  EXPECT_EQ(p.longitude_deg, 120.5);
  EXPECT_EQ(p.latitude_deg, 32.0);
  EXPECT_EQ(p.heading_deg, 225.0);
  EXPECT_NEAR(p.yaw_rad, -0.75 * kPi, 1e-12);  // 90 - 225 = -135 deg
}

TEST(AogFrame, BearingToYaw) {
  EXPECT_NEAR(bearingToYaw(0.0), kPi / 2, 1e-12);     // north
  EXPECT_NEAR(bearingToYaw(90.0), 0.0, 1e-12);        // east
  EXPECT_NEAR(bearingToYaw(180.0), -kPi / 2, 1e-12);  // south
  EXPECT_NEAR(bearingToYaw(270.0), kPi, 1e-12);       // west: +pi, not -pi
  EXPECT_NEAR(bearingToYaw(360.0), kPi / 2, 1e-12);
  EXPECT_NEAR(bearingToYaw(-90.0), kPi, 1e-12);
}

TEST(AogFrame, HelloAndScanAcceptedWhateverTheirCrc) {
  // AgIO's hello carries the fixed CRC byte 0x47; the true sum is 127+200+3+56 = 386 -> 130.
  const FrameParse hello = parseFrame({0x80, 0x81, 0x7F, 0xC8, 0x03, 0x38, 0x00, 0x00, 0x47});
  EXPECT_EQ(hello.error, FrameError::kNone);
  EXPECT_FALSE(hello.frame.crc_ok);
  const FrameParse scan = parseFrame({0x80, 0x81, 0x7F, 0xCA, 0x03, 0xCA, 0xCA, 0x05, 0x00});
  EXPECT_EQ(scan.error, FrameError::kNone);
}

TEST(AogFrame, RepliesByteForByte) {
  // Hello reply with relays 0x0102: CRC 123+123+5+2+1 = 254.
  EXPECT_EQ(machineHelloReply(0x0102), (std::vector<uint8_t>{0x80, 0x81, 0x7B, 0x7B, 0x05, 0x02,
                                                             0x01, 0x00, 0x00, 0x00, 254}));
  // Scan reply, 192.168.5.126 on 192.168.5: CRC 123+203+7+192+168+5+126+192+168+5 = 1189 =
  // 4*256+165.
  EXPECT_EQ(
      scanReply({192, 168, 5, 126}, {192, 168, 5}),
      (std::vector<uint8_t>{0x80, 0x81, 0x7B, 0xCB, 0x07, 192, 168, 5, 126, 192, 168, 5, 165}));
  // Text "Hi" for 3 s in colour 0: CRC 123+221+4+3+0+72+105 = 528 = 2*256+16.
  EXPECT_EQ(textFrame("Hi", 3, 0),
            (std::vector<uint8_t>{0x80, 0x81, 0x7B, 0xDD, 0x04, 0x03, 0x00, 'H', 'i', 16}));
}

TEST(AogFrame, LongTextIsCutAtACharacterBoundary) {
  const std::string text = std::string(249, 'a') + "\xC3\xA9" + "bc";  // e-acute at 249-250
  const auto f = textFrame(text, 2, 1);
  ASSERT_EQ(f[4], 2 + 249);  // LEN: display, colour and the 249 bytes before the e-acute
  EXPECT_EQ(f.size(), 6u + 2 + 249);
  EXPECT_EQ(parseFrame(f).frame.crc_ok, true);
}

TEST(AogFrame, BadFramesSayWhy) {
  auto bad = kSteer;
  bad.back() = 147;
  EXPECT_EQ(parseFrame(bad).error, FrameError::kBadCrc);
  EXPECT_NE(parseFrame(bad).detail.find("CRC 147"), std::string::npos);
  EXPECT_EQ(parseFrame({0x80, 0x81, 0x7F, 0xFE, 0x08}).error, FrameError::kShort);
  std::vector<uint8_t> truncated(kSteer.begin(), kSteer.end() - 2);
  EXPECT_EQ(parseFrame(truncated).error, FrameError::kShort);
  auto longer = kSteer;
  longer.push_back(0);
  EXPECT_EQ(parseFrame(longer).error, FrameError::kBadLength);
  // PGN 254 with LEN 7 (and a correct CRC for those bytes: 127+254+7 = 388 = 256+132).
  EXPECT_EQ(parseFrame({0x80, 0x81, 0x7F, 0xFE, 0x07, 0, 0, 0, 0, 0, 0, 0, 132}).error,
            FrameError::kBadLength);
  // PGN 16 is not one a machine module reads (CRC 127+16+1+0 = 144).
  EXPECT_EQ(parseFrame({0x80, 0x81, 0x7F, 0x10, 0x01, 0x00, 144}).error, FrameError::kUnknownPgn);
  EXPECT_EQ(parseFrame({0x24, 0x47, 0x50, 0x47, 0x47, 0x41}).error, FrameError::kBadHeader);
  EXPECT_THROW(decodeMachineData(parsed(kSteer)), std::invalid_argument);
}

TEST(AogFrame, EncodeRoundTripsAndRefusesOversizedData) {
  const auto f =
      encodeFrame(kSourceAgIO, kPgnSteerData, {0x55, 0x00, 0x01, 0xBB, 0xFE, 0x79, 0x05, 0x80});
  EXPECT_EQ(f, kSteer);
  EXPECT_THROW(encodeFrame(kSourceAgIO, kPgnText, std::vector<uint8_t>(256, 0)),
               std::invalid_argument);
}

TEST(AogFrame, RandomAndTruncatedBytesNeverCrash) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255), len(0, 40);
  size_t ok = 0;
  for (int k = 0; k < 20000; ++k) {
    std::vector<uint8_t> d(static_cast<size_t>(len(rng)));
    for (auto& b : d) b = static_cast<uint8_t>(byte(rng));
    if (k % 2 == 0 && d.size() >= 2) d[0] = 0x80, d[1] = 0x81;  // get past the header
    const FrameParse p = parseFrame(d);
    if (p.error == FrameError::kNone) ++ok;
  }
  for (size_t n = 0; n < kSteer.size(); ++n)
    EXPECT_NE(
        parseFrame(std::vector<uint8_t>(kSteer.begin(), kSteer.begin() + static_cast<long>(n)))
            .error,
        FrameError::kNone);
  EXPECT_LT(ok, 200u);  // random bytes are almost never a frame
}
