#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "pilco/core/error.hpp"
#include "pilco/io/json_writer.hpp"

using namespace pilco;

TEST_CASE("the JSON writer writes objects, arrays and numbers in their shortest round-trip form", "[io][json]") {
  JsonWriter w;
  Vec v(3);
  v << 0.1, -0.0, 1e300;
  w.beginObject().key("name").string("cartpole").key("values").numbers(v).key("n").integer(-3);
  w.key("ok").boolean(true).key("none").null().key("names").strings({"x", "theta"}).key("empty").beginArray().endArray();
  w.endObject();
  CHECK(w.str() ==
        R"({"name":"cartpole","values":[0.1,-0,1e+300],"n":-3,"ok":true,"none":null,"names":["x","theta"],"empty":[]})");
}

TEST_CASE("NaN and infinities are written as null, which JSON has instead", "[io][json]") {
  JsonWriter w;
  w.beginArray().number(std::nan("")).number(std::numeric_limits<double>::infinity()).number(2.5).endArray();
  CHECK(w.str() == "[null,null,2.5]");
}

TEST_CASE("strings are escaped for JSON and cannot end an HTML script element", "[io][json]") {
  CHECK(jsonQuoted("a\"b\\c\nd\te\r") == R"("a\"b\\c\nd\te\r")");
  CHECK(jsonQuoted(std::string("\x01", 1)) == R"("\u0001")");
  CHECK(jsonQuoted("</script><!-- x") == R"("<\/script><\!-- x")");
  CHECK(jsonQuoted("a < b") == R"("a < b")");
  CHECK(jsonQuoted("line\xE2\x80\xA8sep") == R"("line\u2028sep")");
  CHECK(jsonQuoted("caf\xC3\xA9") == "\"caf\xC3\xA9\"");  // other UTF-8 stays as it is
}

TEST_CASE("the JSON writer refuses unbalanced or keyless structures", "[io][json]") {
  {
    JsonWriter w;
    w.beginObject();
    CHECK_THROWS_AS(w.number(1), InvalidArgument);  // a value without a key
  }
  {
    JsonWriter w;
    w.beginArray();
    CHECK_THROWS_AS(w.key("a"), InvalidArgument);
    CHECK_THROWS_AS(w.endObject(), InvalidArgument);
    CHECK_THROWS_AS((void)w.str(), InvalidArgument);  // still open
  }
  {
    JsonWriter w;
    w.number(1);
    CHECK_THROWS_AS(w.number(2), InvalidArgument);  // a second top-level value
  }
  {
    JsonWriter w;
    w.beginObject().key("a");
    CHECK_THROWS_AS(w.endObject(), InvalidArgument);  // a key without its value
  }
}
