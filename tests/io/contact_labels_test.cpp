// Reading contacts from stillpoint reports: the malformed reports the fuzzer found
// (tests/fuzz/compare_fuzzer.cpp) and the costs a small report must not make large.

#include "io/contact_labels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

std::string report(const std::string& frames, const std::string& constraints) {
  return R"({"schema": "stillpoint/1", "take": {"files": ["t.bvh"], "frames": )" + frames +
         R"(}, "constraints": [)" + constraints + "]}";
}

std::string world(const std::string& object, const std::string& start, const std::string& end) {
  return R"({"object": ")" + object + R"(", "reference": "world", "kind": "point", "start": )" +
         start + R"(, "end": )" + end + "}";
}

std::string error_of(const std::string& text) {
  const test::TempFile f(text, "r.json");
  try {
    read_report_contacts(f.path());
  } catch (const InputError& e) {
    return e.message();
  }
  return "no error";
}

TEST(ContactLabels, ReportCountsAreWholeNumbers) {
  // A float, a negative number: converting either to a count was undefined behaviour.
  EXPECT_EQ(error_of(report("6.7e72", "")),
            "expected a whole number for take.frames, found 6.7e+72");
  EXPECT_EQ(error_of(report("12.5", "")), "expected a whole number for take.frames, found 12.5");
  EXPECT_EQ(error_of(report("10", world("Foot", "-1", "3"))),
            "expected a whole number for a constraint's start, found -1");
  EXPECT_EQ(error_of(report("10", world("Foot", "2", "1e3"))),
            "expected a whole number for a constraint's end, found 1000.0");
}

TEST(ContactLabels, AReportsClaimedSizeIsCheckedBeforeAllocating) {
  // 2^31 frames for 2 objects is 4 Gi labels: refused before 512 MiB are allocated.
  const std::string two = world("A", "0", "1") + "," + world("B", "0", "1");
  EXPECT_NE(error_of(report("2147483648", two)).find("expected at most 2^30 contact labels"),
            std::string::npos);
}

TEST(ContactLabels, OverlappingConstraintsCostTheirUnion) {
  // 20 000 constraints over the whole of 2^24 frames: marked once (each frame again and again,
  // 3e11 times, before).
  std::string many;
  for (int k = 0; k < 20000; ++k) {
    many += (k ? "," : "") + world("Foot", "0", "16777215");
  }
  many += "," + world("Foot", "5", "9") + "," + world("Hand", "3", "4");
  const test::TempFile f(report("16777216", many), "r.json");
  const ContactLabels labels = read_report_contacts(f.path());
  ASSERT_EQ(labels.names.size(), 2u);
  EXPECT_EQ(labels.names[0], "Foot");
  EXPECT_EQ(std::count(labels.contact[0].begin(), labels.contact[0].end(), true), 16777216);
  EXPECT_EQ(std::count(labels.contact[1].begin(), labels.contact[1].end(), true), 2);
  EXPECT_TRUE(labels.contact[1][3] && labels.contact[1][4] && !labels.contact[1][5]);
}

// A report's contacts as labels: per object asked for, in that order, the frames a
// constraint against the world covers (their union), none for an object never still, and
// nothing from constraints against another object.
TEST(ContactLabels, WorldContactsOfADetection) {
  Take take;
  take.frames = 10;
  take.fps = 100.0;
  for (const char* name : {"Hips", "Left, foot", "Box"}) {
    Object o;
    o.name = name;
    take.objects.push_back(o);
  }
  using test::constraint;
  const std::vector<Constraint> found = {constraint(1, std::nullopt, 2, 5),
                                         constraint(1, std::nullopt, 4, 7), constraint(1, 2, 0, 9),
                                         constraint(2, std::nullopt, 8, 9)};
  const ContactLabels labels = world_contacts(take, found, {1, 0, 2});
  ASSERT_EQ(labels.names, (std::vector<std::string>{"Left, foot", "Hips", "Box"}));
  EXPECT_EQ(labels.contact[0],
            (std::vector<bool>{false, false, true, true, true, true, true, true, false, false}));
  EXPECT_EQ(labels.contact[1], std::vector<bool>(10, false));
  EXPECT_EQ(std::count(labels.contact[2].begin(), labels.contact[2].end(), true), 2);
  // Written and read back as a label CSV: the name with a comma is quoted.
  std::ostringstream csv;
  write_contact_csv(csv, labels);
  EXPECT_EQ(csv.str().substr(0, csv.str().find('\n')), "frame,\"Left, foot\",Hips,Box");
  EXPECT_EQ(csv.str().substr(csv.str().rfind('\n', csv.str().size() - 2) + 1), "9,0,0,1\n");
  const test::TempFile f(csv.str(), "labels.csv");
  const ContactLabels back = read_contact_csv(f.path());
  EXPECT_EQ(back.frames, 10u);
  EXPECT_EQ(back.names, labels.names);
  EXPECT_EQ(back.contact, labels.contact);
}

TEST(ContactLabels, CsvNamesMayBeQuoted) {
  const test::TempFile f("frame,\"a \"\"b\"\", c\",d\n0,1,0\n1,0,1\n", "labels.csv");
  const ContactLabels labels = read_contact_csv(f.path());
  ASSERT_EQ(labels.names, (std::vector<std::string>{"a \"b\", c", "d"}));
  EXPECT_EQ(labels.contact[0], (std::vector<bool>{true, false}));
  // Written back, quoted again; a control character becomes '?', so a row stays one line.
  ContactLabels odd = labels;
  odd.names[1] = "d\ne";
  std::ostringstream csv;
  write_contact_csv(csv, odd);
  EXPECT_EQ(csv.str(), "frame,\"a \"\"b\"\", c\",d?e\n0,1,0\n1,0,1\n");
}

}  // namespace
}  // namespace stillpoint
