// StrictXmlSceneReader on small XML strings: what Teuchos' reader would take silently is refused
// with the parameter's full path, what is valid converts as Teuchos converts it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <Teuchos_Array.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/StrictXmlSceneReader.hpp"

using grainbridge::InputError;
using grainbridge::StrictXmlSceneReader;

namespace {

/// A scene whose root is named "scene" (messages still say "grainbridge") around \p body.
std::string scene(const std::string& body) {
  return "<ParameterList name=\"scene\"><ParameterList name=\"Particles\">" + body +
         "</ParameterList></ParameterList>";
}

std::string parameter(const std::string& name, const std::string& type, const std::string& value) {
  return "<Parameter name=\"" + name + "\" type=\"" + type + "\" value=\"" + value + "\"/>";
}

/// The message of the InputError that reading \p xml throws; fails the test when none is thrown.
std::string refusal(const std::string& xml) {
  try {
    StrictXmlSceneReader().readString(xml);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << xml;
  return "";
}

bool accepts(const std::string& type, const std::string& value) {
  return StrictXmlSceneReader::valueProblem(type, value).empty();
}

}  // namespace

TEST(StrictXmlSceneReader, ValidSceneConvertsAsTeuchosDoes) {
  const auto list = StrictXmlSceneReader().readString(scene(
      parameter("Radius", "double", " 5.0e-4 ") + parameter("Count", "int", "-7") +
      parameter("Print", "bool", "Yes") + parameter("Law", "string", "0.5 mm") +
      parameter("Ids", "Array(int)", "{0, -1}") + parameter("Xs", "Array(double)", "{ }") +
      parameter("Components", "Array(string)", "{x, y, rotation}") +
      "<ParameterList name=\"Bond\">" + parameter("Radius", "double", "1") + "</ParameterList>"));
  const auto& p = list->sublist("Particles");
  EXPECT_EQ(p.get<double>("Radius"), 5.0e-4);
  EXPECT_EQ(p.get<int>("Count"), -7);
  EXPECT_TRUE(p.get<bool>("Print"));
  EXPECT_EQ(p.get<std::string>("Law"), "0.5 mm");
  EXPECT_EQ(p.get<Teuchos::Array<int>>("Ids").toVector(), (std::vector<int>{0, -1}));
  EXPECT_TRUE(p.get<Teuchos::Array<double>>("Xs").empty());
  EXPECT_EQ(p.get<Teuchos::Array<std::string>>("Components").size(), 3u);
  EXPECT_EQ(p.sublist("Bond").get<double>("Radius"), 1.0);  // same name, other list: fine
}

TEST(StrictXmlSceneReader, MessagesNameThePathAndWhatIsExpected) {
  const std::string unit = refusal(scene(parameter("Radius", "double", "0.5 mm")));
  EXPECT_NE(unit.find("parameter \"grainbridge->Particles->Radius\": value \"0.5 mm\" is not a valid double"),
            std::string::npos) << unit;
  EXPECT_NE(unit.find("no unit"), std::string::npos) << unit;
  const std::string fraction = refusal(scene(parameter("Count", "int", "5.5")));
  EXPECT_NE(fraction.find("\"grainbridge->Particles->Count\": value \"5.5\" is not a valid int: "
                          "expected a whole number"), std::string::npos) << fraction;
  const std::string word = refusal(scene(parameter("Print", "bool", "on")));
  EXPECT_NE(word.find("value \"on\" is not a valid bool: expected true or false"), std::string::npos) << word;
  const std::string braces = refusal(scene(parameter("Ids", "Array(int)", "1,2")));
  EXPECT_NE(braces.find("value \"1,2\" is not a valid Array(int): expected {a, b, ...}"),
            std::string::npos) << braces;
  const std::string element = refusal(scene(parameter("Xs", "Array(double)", "{1, 2 m}")));
  EXPECT_NE(element.find("is not a valid Array(double): element 2 (\"2 m\") is not a valid double"),
            std::string::npos) << element;
  const std::string nested = refusal(
      "<ParameterList name=\"x\"><ParameterList name=\"A\"><ParameterList name=\"B\">" +
      parameter("N", "int", "abc") + "</ParameterList></ParameterList></ParameterList>");
  EXPECT_NE(nested.find("\"grainbridge->A->B->N\""), std::string::npos) << nested;
}

TEST(StrictXmlSceneReader, NameTwiceInOneList) {
  const std::string param = refusal(scene(parameter("Radius", "double", "1") + parameter("Radius", "double", "2")));
  EXPECT_NE(param.find("parameter \"grainbridge->Particles->Radius\" is given twice in \"grainbridge->Particles\""),
            std::string::npos) << param;
  const std::string sub = refusal(scene("<ParameterList name=\"Bond\"/><ParameterList name=\"Bond\"/>"));
  EXPECT_NE(sub.find("sublist \"grainbridge->Particles->Bond\" is given twice"), std::string::npos) << sub;
  const std::string mixed = refusal(scene(parameter("Bond", "string", "x") + "<ParameterList name=\"Bond\"/>"));
  EXPECT_NE(mixed.find("(as a parameter and as a sublist)"), std::string::npos) << mixed;
}

TEST(StrictXmlSceneReader, Ints) {
  for (const char* v : {"0", "-2147483648", "2147483647", " 42 ", "+7", "007"}) EXPECT_TRUE(accepts("int", v)) << v;
  for (const char* v : {"", " ", "+", "5.5", "1e3", "2147483648", "-2147483649", "0x10", "5 steps", "abc", "1 2"})
    EXPECT_FALSE(accepts("int", v)) << v;
}

TEST(StrictXmlSceneReader, Doubles) {
  for (const char* v : {"0", "5e-4", " -0.25 ", "+3.", ".5", "2.9E+10", "1e-400"}) EXPECT_TRUE(accepts("double", v)) << v;
  for (const char* v : {"", "abc", "0.5 mm", "0.5mm", "1e400", "inf", "nan", "0x10", "1.0.0", "1e", "-", "1,5"})
    EXPECT_FALSE(accepts("double", v)) << v;
}

TEST(StrictXmlSceneReader, BoolsAreTeuchosSpellingsExactly) {
  // Teuchos::XMLObject::getRequiredBool: TRUE YES 1 FALSE NO 0, compared in capitals, not trimmed.
  for (const char* v : {"true", "FALSE", "Yes", "no", "1", "0", "tRuE"}) EXPECT_TRUE(accepts("bool", v)) << v;
  for (const char* v : {"", "on", "off", "t", "f", "y", " true", "true ", "2", "truth"})
    EXPECT_FALSE(accepts("bool", v)) << v;
}

TEST(StrictXmlSceneReader, Arrays) {
  for (const char* v : {"{}", " { } ", "{1}", "{ -1 , 2 }"}) EXPECT_TRUE(accepts("Array(int)", v)) << v;
  for (const char* v : {"", "1,2", "{1,2", "1}", "{1,,2}", "{1,}", "{,}", "{1.5}", "{x}", "{{1}}"})
    EXPECT_FALSE(accepts("Array(int)", v)) << v;
  EXPECT_TRUE(accepts("Array(double)", "{1e-3, -2.5}"));
  EXPECT_FALSE(accepts("Array(double)", "{1e-3 m}"));
  EXPECT_TRUE(accepts("Array(string)", "{x, y rotation}"));
  EXPECT_FALSE(accepts("Array(string)", "{x, , y}"));
}

TEST(StrictXmlSceneReader, OtherTypesAreLeftToTeuchos) {
  EXPECT_TRUE(accepts("string", ""));
  EXPECT_TRUE(accepts("float", "whatever"));
  EXPECT_TRUE(accepts("Array(float)", "whatever"));
}

TEST(StrictXmlSceneReader, ParseValueForTheCommandLine) {
  EXPECT_EQ(StrictXmlSceneReader::parseValue("a->b", "double", "2.5e-3").getValue<double>(nullptr), 2.5e-3);
  EXPECT_EQ(StrictXmlSceneReader::parseValue("a->b", "bool", "no").getValue<bool>(nullptr), false);
  EXPECT_EQ(StrictXmlSceneReader::parseValue("a->b", "Array(int)", "{3, 4}").getValue<Teuchos::Array<int>>(nullptr).toVector(),
            (std::vector<int>{3, 4}));
  try {
    StrictXmlSceneReader::parseValue("grainbridge->Particles->Ids", "Array(int)", "{0.5}");
    ADD_FAILURE() << "{0.5} accepted as Array(int)";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter \"grainbridge->Particles->Ids\": value \"{0.5}\" is not a "
                                         "valid Array(int)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(StrictXmlSceneReader::parseValue("a", "double", "0.5mm"), InputError);
}

TEST(StrictXmlSceneReader, TeuchosErrorsAreCannotRead) {
  EXPECT_NE(refusal("<grainbridge/>").find("cannot read scene string as a Teuchos XML ParameterList"),
            std::string::npos);
  EXPECT_NE(refusal("<ParameterList name=\"x\"><Parameter name=\"a\"").find("cannot read scene"),
            std::string::npos);
  EXPECT_NE(refusal(scene(parameter("a", "no such type", "1"))).find("cannot read scene"), std::string::npos);
}
