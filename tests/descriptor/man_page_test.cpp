// The descriptor man page must describe exactly the registry's descriptors, with the kinds
// each accepts, so that the page cannot drift from the code.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "mdesc/descriptor/registry.hpp"

namespace mdesc::descriptor {
namespace {

std::string read_man_page() {
  std::ifstream in(std::string(MDESC_SOURCE_DIR) + "/man/mdesc-descriptors.7");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(DescriptorManPage, HasASectionPerDescriptorWithItsKinds) {
  const std::string page = read_man_page();
  ASSERT_FALSE(page.empty());
  std::size_t sections = 0;
  for (std::size_t p = page.find("\n.SS "); p != std::string::npos;
       p = page.find("\n.SS ", p + 1)) {
    const std::string line = page.substr(p + 5, page.find('\n', p + 1) - p - 5);
    ++sections;
    const auto* d = find_descriptor(line.substr(0, line.find(' ')));
    ASSERT_NE(d, nullptr) << "the man page describes an unknown descriptor: " << line;
    // "(line, frame, plane)": exactly the accepted kinds.
    for (AttributeKind k : all_kinds())
      EXPECT_EQ(line.find(std::string(kind_name(k))) != std::string::npos, accepts(*d, k))
          << line << " / " << kind_name(k);
    if (d->takes_number) {
      EXPECT_NE(line.find(std::string(d->number_name)), std::string::npos);
    }
  }
  EXPECT_EQ(sections, all_descriptors().size());
  EXPECT_NE(page.find("WHERE THIS DEPARTS FROM THE PAPER"), std::string::npos);
}

}  // namespace
}  // namespace mdesc::descriptor
