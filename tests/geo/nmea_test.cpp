#include "geo/nmea.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace umbra::geo {
namespace {

constexpr double kMinute4 = 1e-4 / 60.0;  // resolution of ddmm.mmmm, degrees

TEST(DecodeNmeaAngle, HandComputedValues) {
  // Four- and five-digit degree fields as CARMEN's NMEAGGA writes them.
  auto lat = decode_nmea_angle("4521.3718", 'N', false);
  ASSERT_TRUE(lat);
  EXPECT_NEAR(lat->degrees, 45.35619666666667, 1e-12);  // 45 + 21.3718 / 60
  EXPECT_NEAR(lat->resolution_deg, kMinute4, 1e-18);
  auto lon = decode_nmea_angle("11834.5527", 'W', true);
  ASSERT_TRUE(lon);
  EXPECT_NEAR(lon->degrees, -(118.0 + 34.5527 / 60.0), 1e-12);
  EXPECT_NEAR(lon->degrees, -118.575878, 1e-6);
  auto lat2 = decode_nmea_angle("5102.4410", 'N', false);
  ASSERT_TRUE(lat2);
  EXPECT_NEAR(lat2->degrees, 51.04068333333333, 1e-12);
  auto lon2 = decode_nmea_angle("00615.0200", 'E', true);
  ASSERT_TRUE(lon2);
  EXPECT_NEAR(lon2->degrees, 6.0 + 15.02 / 60.0, 1e-12);
}

TEST(DecodeNmeaAngle, SouthWestNegativeAndCarmenDroppedLeadingZeros) {
  // CARMEN prints the angle as a double ("%lf"): 006 deg 15.02 min becomes "615.020000".
  auto lon = decode_nmea_angle("615.020000", 'W', true);
  ASSERT_TRUE(lon);
  EXPECT_NEAR(lon->degrees, -(6.0 + 15.02 / 60.0), 1e-12);
  EXPECT_NEAR(lon->resolution_deg, 1e-6 / 60.0, 1e-20);
  auto lat = decode_nmea_angle("3351.5", 'S', false);
  ASSERT_TRUE(lat);
  EXPECT_NEAR(lat->degrees, -(33.0 + 51.5 / 60.0), 1e-12);
  EXPECT_NEAR(lat->resolution_deg, 0.1 / 60.0, 1e-16);
  auto zero = decode_nmea_angle("0.0", 'N', false);  // the datasets' no-fix lines
  ASSERT_TRUE(zero);
  EXPECT_NEAR(zero->degrees, 0.0, 1e-15);
  auto whole = decode_nmea_angle("4521", 'N', false);  // no decimals: 1 minute
  ASSERT_TRUE(whole);
  EXPECT_NEAR(whole->degrees, 45.35, 1e-12);
  EXPECT_NEAR(whole->resolution_deg, 1.0 / 60.0, 1e-15);
  auto dot = decode_nmea_angle("4521.", 'N', false);  // a point without decimals
  ASSERT_TRUE(dot);
  EXPECT_NEAR(dot->degrees, 45.35, 1e-12);
  EXPECT_NEAR(dot->resolution_deg, 1.0 / 60.0, 1e-15);
  auto limit = decode_nmea_angle("18000.0000", 'E', true);
  ASSERT_TRUE(limit);
  EXPECT_NEAR(limit->degrees, 180.0, 1e-12);
}

TEST(DecodeNmeaAngle, RejectsMalformedText) {
  EXPECT_FALSE(decode_nmea_angle("4560.0000", 'N', false));  // minutes = 60
  EXPECT_FALSE(decode_nmea_angle("4799.1000", 'N', false));  // minutes = 99
  EXPECT_TRUE(decode_nmea_angle("4759.9999", 'N', false));
  EXPECT_FALSE(decode_nmea_angle("4521.3718", 'X', false));  // bad hemisphere
  EXPECT_FALSE(decode_nmea_angle("4521.3718", 'E', false));  // longitude letter for a latitude
  EXPECT_FALSE(decode_nmea_angle("11834.5527", 'N', true));  // latitude letter for a longitude
  EXPECT_FALSE(decode_nmea_angle("4521.3718", 'n', false));  // NMEA letters are upper case
  EXPECT_FALSE(decode_nmea_angle("", 'N', false));
  EXPECT_FALSE(decode_nmea_angle(".5", 'N', false));
  EXPECT_FALSE(decode_nmea_angle("abc", 'N', false));
  EXPECT_FALSE(decode_nmea_angle("47a9.6894", 'N', false));
  EXPECT_FALSE(decode_nmea_angle("4521.37.18", 'N', false));
  EXPECT_FALSE(decode_nmea_angle("-4521.3718", 'N', false));
  EXPECT_FALSE(decode_nmea_angle("4521.3718 ", 'N', false));
  EXPECT_FALSE(decode_nmea_angle("9100.0000", 'N', false));  // 91 degrees
  EXPECT_FALSE(decode_nmea_angle("9000.0001", 'N', false));  // just past the pole
  EXPECT_FALSE(decode_nmea_angle("18000.0001", 'E', true));
  EXPECT_FALSE(decode_nmea_angle("11834.5527", 'N', false));  // 5 integer digits for a latitude
  EXPECT_FALSE(decode_nmea_angle("118834.5527", 'E', true));  // 6 for a longitude
}

TEST(EncodeNmeaAngle, KnownValuesAndHemispheres) {
  char h = '?';
  EXPECT_EQ(encode_nmea_angle(45.3561966667, false, 4, &h), "4521.3718");
  EXPECT_EQ(h, 'N');
  EXPECT_EQ(encode_nmea_angle(-(118.0 + 34.5527 / 60.0), true, 4, &h), "11834.5527");
  EXPECT_EQ(h, 'W');
  EXPECT_EQ(encode_nmea_angle(6.0 + 15.02 / 60.0, true, 4, &h), "00615.0200");
  EXPECT_EQ(h, 'E');
  EXPECT_EQ(encode_nmea_angle(-0.5, false, 2, &h), "0030.00");
  EXPECT_EQ(h, 'S');
  EXPECT_EQ(encode_nmea_angle(47.5, false, 0, &h), "4730");
}

TEST(EncodeNmeaAngle, RoundsAndCarriesSixtyMinutesIntoDegrees) {
  char h = '?';
  // 47.99999999 deg = 47 deg 59.9999994 min: rounds to 60.0000 min = 48 deg.
  EXPECT_EQ(encode_nmea_angle(47.99999999, false, 4, &h), "4800.0000");
  EXPECT_EQ(encode_nmea_angle(-122.999999999, true, 4, &h), "12300.0000");
  EXPECT_EQ(h, 'W');
  // Rounds half a unit up: 10 deg 0.00005 min -> 0.0001 min.
  EXPECT_EQ(encode_nmea_angle(10.0 + 0.000051 / 60.0, false, 4, &h), "1000.0001");
  EXPECT_EQ(encode_nmea_angle(10.0 + 0.000049 / 60.0, false, 4, &h), "1000.0000");
}

TEST(EncodeNmeaAngle, RejectsInvalidArguments) {
  char h = '?';
  EXPECT_THROW(encode_nmea_angle(90.5, false, 4, &h), std::invalid_argument);
  EXPECT_THROW(encode_nmea_angle(-180.5, true, 4, &h), std::invalid_argument);
  EXPECT_THROW(encode_nmea_angle(std::nan(""), false, 4, &h), std::invalid_argument);
  EXPECT_THROW(encode_nmea_angle(10.0, false, -1, &h), std::invalid_argument);
  EXPECT_THROW(encode_nmea_angle(10.0, false, 9, &h), std::invalid_argument);
}

TEST(NmeaAngle, EncodeDecodeRoundTripWithinHalfAResolution) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> lat(-90.0, 90.0), lon(-180.0, 180.0);
  for (int decimals = 0; decimals <= 8; ++decimals) {
    const double resolution = std::pow(10.0, -decimals) / 60.0;
    for (int k = 0; k < 200; ++k) {
      for (bool is_longitude : {false, true}) {
        const double value = is_longitude ? lon(rng) : lat(rng);
        char h = '?';
        const std::string text = encode_nmea_angle(value, is_longitude, decimals, &h);
        const auto back = decode_nmea_angle(text, h, is_longitude);
        ASSERT_TRUE(back) << text << " " << h;
        EXPECT_LE(std::abs(back->degrees - value), resolution / 2.0 + 1e-12) << text;
        EXPECT_NEAR(back->resolution_deg, resolution, resolution * 1e-12);
      }
    }
  }
}

TEST(DecodeNmeaUtc, ParsesHhmmss) {
  EXPECT_NEAR(*decode_nmea_utc("123519.00"), 12 * 3600 + 35 * 60 + 19.0, 1e-9);
  EXPECT_NEAR(*decode_nmea_utc("123519"), 45319.0, 1e-9);
  EXPECT_NEAR(*decode_nmea_utc("000001.25"), 1.25, 1e-12);
  EXPECT_NEAR(*decode_nmea_utc("100.000"), 60.0, 1e-12);   // CARMEN's "%lf" of 000100
  EXPECT_NEAR(*decode_nmea_utc("235960"), 86400.0, 1e-9);  // leap second
  EXPECT_FALSE(decode_nmea_utc("240000"));
  EXPECT_FALSE(decode_nmea_utc("126000"));
  EXPECT_FALSE(decode_nmea_utc("1099.000"));  // 00:10:99
  EXPECT_FALSE(decode_nmea_utc(""));
  EXPECT_FALSE(decode_nmea_utc("12:35:19"));
  EXPECT_FALSE(decode_nmea_utc("1234567"));
  EXPECT_FALSE(decode_nmea_utc("-123519"));
}

}  // namespace
}  // namespace umbra::geo
