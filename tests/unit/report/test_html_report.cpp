#include <catch2/catch.hpp>

#include <string>

#include "pilco/io/json_writer.hpp"
#include "pilco/report/html_report.hpp"
#include "pilco/report/web_assets.hpp"

using namespace pilco;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

}  // namespace

TEST_CASE("the report page embeds the charting libraries, their licences, the page's script and the data",
          "[report]") {
  const auto libraries = webLibraries();
  REQUIRE(libraries.size() == 3);
  for (const WebLibrary& library : libraries) {
    CHECK(library.script.size() > 10000);
    CHECK(library.licence.find("Redistribution and use in source and binary forms") != std::string_view::npos);
  }
  CHECK(reportScript().find("vegaEmbed(") != std::string_view::npos);
  CHECK(reportStyle().find(".card") != std::string_view::npos);

  JsonWriter w;
  w.beginObject().key("name").string("a </script> name").endObject();
  const std::string page = reportHtml(w.str());
  CHECK(page.starts_with("<!doctype html>"));
  // Four scripts of code and one of data, each closed once: the data cannot end its element.
  CHECK(count(page, "<script") == 5);
  CHECK(count(page, "</script>") == 5);
  CHECK(page.find(R"({"name":"a <\/script> name"})") != std::string::npos);
  CHECK(page.find(std::string(libraries[0].script.substr(0, 200))) != std::string::npos);
  // Nothing is fetched: no script or style sheet comes from elsewhere.
  CHECK(page.find("<script src") == std::string::npos);
  CHECK(page.find("<link") == std::string::npos);
  CHECK(count(page, "(BSD-3-Clause)") == 3);
}
