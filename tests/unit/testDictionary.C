// Dictionary: OpenFOAM syntax, typed getters, and error messages that name file, line and keyword.
#include "core/FatalError.H"
#include "dictionary/Dictionary.H"

#include <gtest/gtest.h>
#include "TestSupport.H"

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using sph::Dictionary;
using sph::FatalError;
using sphtest::errorOf;

namespace {

const char* const file = "system/controlDict";

Dictionary parse(const std::string& text) { return Dictionary::parse(text, file); }

std::string parseError(const std::string& text) {
    return errorOf([&] { parse(text); });
}

// Every message must start with "file:line: " and name the keyword where there is one.
void expectError(const std::string& message, int line, const std::string& keyword = "") {
    const std::string prefix = std::string(file) + ":" + std::to_string(line) + ": ";
    EXPECT_EQ(message.rfind(prefix, 0), 0u) << "message: " << message << "\nexpected prefix: " << prefix;
    if (!keyword.empty()) {
        EXPECT_NE(message.find("'" + keyword + "'"), std::string::npos) << "message: " << message;
    }
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

const std::string controlDict = Dictionary::header("system", "controlDict") + R"(
application     sphSolve;   // the solver

startFrom       startTime;
startTime       0;
endTime         1e-3;
deltaT          0.05;
writeInterval   -2.5;
nSteps          100;
title           "dam break";
/* a block comment
   over several lines */
writeVTK        yes;
domain
{
    min (0 0 0);
    max (1.5 2 -3e-2);
    open (zMax yMin);
    nested ((1 2) (3));
    box
    {
        radius 0.1;
    };
}
)";

} // namespace

TEST(Dictionary, ParsesEntriesNumbersWordsAndStrings) {
    const Dictionary d = parse(controlDict);
    EXPECT_EQ(d.fileName(), file);
    EXPECT_EQ(d.line(), 1);
    EXPECT_EQ(d.word("application"), "sphSolve");
    EXPECT_DOUBLE_EQ(d.scalar("startTime"), 0.0);
    EXPECT_DOUBLE_EQ(d.scalar("endTime"), 1e-3);
    EXPECT_DOUBLE_EQ(d.scalar("deltaT"), 0.05);
    EXPECT_DOUBLE_EQ(d.scalar("writeInterval"), -2.5);
    EXPECT_EQ(d.integer("nSteps"), 100);
    EXPECT_EQ(d.word("title"), "dam break");
    EXPECT_EQ(d.tokens("title").at(0).kind, sph::Token::String);
    EXPECT_EQ(d.tokens("endTime").at(0).kind, sph::Token::Number);
    EXPECT_EQ(d.tokens("endTime").at(0).text, "1e-3");
    EXPECT_TRUE(d.boolean("writeVTK", false));
}

TEST(Dictionary, KeysInFileOrderWithoutFoamFile) {
    const Dictionary d = parse(controlDict);
    const std::vector<std::string> expected = {"application", "startFrom", "startTime",
                                               "endTime",     "deltaT",    "writeInterval",
                                               "nSteps",      "title",     "writeVTK",
                                               "domain"};
    EXPECT_EQ(d.keys(), expected);
    EXPECT_TRUE(d.found("FoamFile"));
    EXPECT_NO_THROW(d.checkKeys(expected));
}

TEST(Dictionary, ListsAndNestedDictionaries) {
    const Dictionary d = parse(controlDict);
    ASSERT_TRUE(d.isDict("domain"));
    EXPECT_FALSE(d.isDict("endTime"));
    EXPECT_FALSE(d.isDict("noSuchKey"));
    const Dictionary& domain = d.subDict("domain");
    EXPECT_EQ(domain.vector("min", 3), (std::vector<double>{0, 0, 0}));
    EXPECT_EQ(domain.scalarList("max"), (std::vector<double>{1.5, 2, -3e-2}));
    EXPECT_EQ(domain.wordList("open"), (std::vector<std::string>{"zMax", "yMin"}));
    const std::vector<sph::Token>& nested = domain.tokens("nested");
    ASSERT_EQ(nested.size(), 1u);
    ASSERT_EQ(nested[0].kind, sph::Token::List);
    ASSERT_EQ(nested[0].items.size(), 2u);
    EXPECT_EQ(nested[0].items[0].items.size(), 2u);
    EXPECT_EQ(nested[0].items[1].items.at(0).text, "3");
    // "box { ... };" : the semicolon after the brace is tolerated.
    EXPECT_DOUBLE_EQ(domain.subDict("box").scalar("radius"), 0.1);
    EXPECT_EQ(domain.keys(), (std::vector<std::string>{"min", "max", "open", "nested", "box"}));
}

TEST(Dictionary, LineNumbersCountCommentsAndHeader) {
    const Dictionary d = parse("// line 1\n/* line 2\n line 3 */ a 1;\n\nb\n{\n  c 2;\n}\n");
    EXPECT_EQ(d.lineOf("a"), 3);
    EXPECT_EQ(d.lineOf("b"), 5);
    EXPECT_EQ(d.subDict("b").line(), 6);  // where the sub-dictionary opens
    EXPECT_EQ(d.subDict("b").lineOf("c"), 7);
    const Dictionary c = parse(controlDict);
    EXPECT_EQ(c.lineOf("application"), 14);  // after the 13 header lines (and one blank line)
    EXPECT_EQ(c.subDict("domain").lineOf("open"), 30);
}

TEST(Dictionary, CommentsOfBothKindsAndWordsWithSlashes) {
    const Dictionary d = parse("a 1; // b 2;\n/* c 3; */ path constant/polyMesh; d /*x*/ 4;//e\n");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "path", "d"}));
    EXPECT_EQ(d.word("path"), "constant/polyMesh");
    EXPECT_DOUBLE_EQ(d.scalar("d"), 4.0);
}

TEST(Dictionary, FallbacksApplyOnlyWhenMissing) {
    const Dictionary d = parse("n 3; s abc; f off;");
    EXPECT_DOUBLE_EQ(d.scalar("x", 2.5), 2.5);
    EXPECT_EQ(d.integer("x", 7), 7);
    EXPECT_EQ(d.integer("n", 7), 3);
    EXPECT_EQ(d.word("x", {"a", "b"}, "b"), "b");
    EXPECT_FALSE(d.boolean("f", true));
    EXPECT_TRUE(d.boolean("x", true));
    // A present but bad value is still an error.
    expectError(errorOf([&] { d.scalar("s", 1.0); }), 1, "s");
    expectError(errorOf([&] { d.word("s", {"a", "b"}, "a"); }), 1, "s");
}

TEST(Dictionary, BooleanSpellings) {
    const Dictionary d = parse("a yes; b no; c true; d false; e on; f off; g maybe; h 1;");
    EXPECT_TRUE(d.boolean("a", false));
    EXPECT_FALSE(d.boolean("b", true));
    EXPECT_TRUE(d.boolean("c", false));
    EXPECT_FALSE(d.boolean("d", true));
    EXPECT_TRUE(d.boolean("e", false));
    EXPECT_FALSE(d.boolean("f", true));
    const std::string message = errorOf([&] { d.boolean("g", false); });
    expectError(message, 1, "g");
    EXPECT_TRUE(contains(message, "got 'maybe'")) << message;
    expectError(errorOf([&] { d.boolean("h", false); }), 1, "h");
}

TEST(Dictionary, WrongTypeErrorsNameLineAndKeyword) {
    const Dictionary d = parse("a 1;\nendTime abc;\nn 2.5;\nv (1 2 3);\nw 1 2;\ns { x 1; }\nl (a 1);\n");
    EXPECT_EQ(errorOf([&] { d.scalar("endTime"); }),
              "system/controlDict:2: keyword 'endTime': expected a number, got 'abc'");
    expectError(errorOf([&] { d.integer("n"); }), 3, "n");
    expectError(errorOf([&] { d.scalar("v"); }), 4, "v");
    expectError(errorOf([&] { d.scalar("w"); }), 5, "w");
    expectError(errorOf([&] { d.word("a"); }), 1, "a");
    expectError(errorOf([&] { d.scalarList("a"); }), 1, "a");
    expectError(errorOf([&] { d.scalarList("l"); }), 7, "l");
    expectError(errorOf([&] { d.wordList("v"); }), 4, "v");
    // Sub-dictionary accessors on a plain entry and value accessors on a sub-dictionary.
    const std::string notDict = errorOf([&] { d.subDict("a"); });
    expectError(notDict, 1, "a");
    EXPECT_TRUE(contains(notDict, "sub-dictionary")) << notDict;
    const std::string isDict = errorOf([&] { d.scalar("s"); });
    expectError(isDict, 6, "s");
    EXPECT_TRUE(contains(isDict, "sub-dictionary")) << isDict;
    expectError(errorOf([&] { d.tokens("s"); }), 6, "s");
}

TEST(Dictionary, NumbersAreDecimalOnly) {
    const Dictionary d = parse("a inf; b 0x10; c 1e; d .5; e +2; f 1.;");
    expectError(errorOf([&] { d.scalar("a"); }), 1, "a");
    expectError(errorOf([&] { d.scalar("b"); }), 1, "b");
    expectError(errorOf([&] { d.scalar("c"); }), 1, "c");
    EXPECT_DOUBLE_EQ(d.scalar("d"), 0.5);
    EXPECT_DOUBLE_EQ(d.scalar("e"), 2.0);
    EXPECT_DOUBLE_EQ(d.scalar("f"), 1.0);
}

TEST(Dictionary, MissingKeyword) {
    const Dictionary d = parse("a 1;\nsolver\n{\n  b 2;\n}\n");
    EXPECT_EQ(errorOf([&] { d.scalar("endTime"); }), "system/controlDict: keyword 'endTime' is missing");
    const std::string sub = errorOf([&] { d.subDict("solver").scalar("c"); });
    expectError(sub, 3, "c");  // the line where the sub-dictionary opens
    EXPECT_TRUE(contains(sub, "is missing")) << sub;
    EXPECT_TRUE(contains(sub, "'solver'")) << sub;
    EXPECT_EQ(errorOf([&] { d.subDict("nope"); }), "system/controlDict: keyword 'nope' is missing");
}

TEST(Dictionary, UnknownKeywordListsValidOnes) {
    const Dictionary d =
        parse(Dictionary::header("system", "controlDict") + "startFrom startTime;\nendTme 1;\n");
    EXPECT_EQ(errorOf([&] { d.checkKeys({"startFrom", "startTime", "endTime"}); }),
              "system/controlDict:14: unknown keyword 'endTme' in system/controlDict; "
              "valid keywords: startFrom, startTime, endTime");
    const Dictionary s = parse("geometry\n{\n  box\n  {\n    radius 1;\n    colour red;\n  }\n}\n");
    const std::string message = errorOf([&] { s.subDict("geometry").subDict("box").checkKeys({"radius"}); });
    expectError(message, 6, "colour");
    EXPECT_TRUE(contains(message, "geometry.box")) << message;
    EXPECT_TRUE(contains(message, "valid keywords: radius")) << message;
}

TEST(Dictionary, BadWordValueListsValidOnes) {
    const Dictionary d = parse("\nstartFrom lastTime;\n");
    EXPECT_EQ(errorOf([&] { d.word("startFrom", {"startTime", "latestTime"}); }),
              "system/controlDict:2: keyword 'startFrom': bad value 'lastTime'; "
              "expected startTime or latestTime");
    const std::string three = errorOf([&] { d.word("startFrom", {"a", "b", "c"}); });
    EXPECT_TRUE(contains(three, "expected a, b or c")) << three;
    const std::string one = errorOf([&] { d.word("startFrom", {"a"}); });
    EXPECT_TRUE(contains(one, "expected a")) << one;
    EXPECT_EQ(d.word("startFrom", {"startTime", "lastTime"}), "lastTime");
}

TEST(Dictionary, PositiveScalar) {
    const Dictionary d = parse("a 0.5;\nb 0;\nc -1;\n");
    EXPECT_DOUBLE_EQ(d.positiveScalar("a"), 0.5);
    const std::string zero = errorOf([&] { d.positiveScalar("b"); });
    expectError(zero, 2, "b");
    EXPECT_TRUE(contains(zero, "positive")) << zero;
    expectError(errorOf([&] { d.positiveScalar("c"); }), 3, "c");
}

TEST(Dictionary, VectorOfWrongLength) {
    const Dictionary d = parse("a (1 2);\nb (1 2 3 4);\nc (1 x 3);\n");
    const std::string shortList = errorOf([&] { d.vector("a", 3); });
    expectError(shortList, 1, "a");
    EXPECT_TRUE(contains(shortList, "expected a list of 3 numbers")) << shortList;
    expectError(errorOf([&] { d.vector("b", 3); }), 2, "b");
    const std::string word = errorOf([&] { d.vector("c", 3); });
    expectError(word, 3, "c");
    EXPECT_TRUE(contains(word, "expected a list of 3 numbers")) << word;
    EXPECT_EQ(d.vector("a", 2), (std::vector<double>{1, 2}));
}

TEST(Dictionary, FailHelper) {
    const Dictionary d = parse("\nnu 1;\nsub { }\n");
    EXPECT_EQ(errorOf([&] { d.fail("nu", "must be below 0.5"); }),
              "system/controlDict:2: keyword 'nu': must be below 0.5");
    EXPECT_EQ(errorOf([&] { d.fail("rho", "is required"); }),
              "system/controlDict: keyword 'rho': is required");
    expectError(errorOf([&] { d.subDict("sub").fail("rho", "x"); }), 3, "rho");
}

TEST(Dictionary, SyntaxErrors) {
    // Unterminated brace: reported where the sub-dictionary opens.
    expectError(parseError("a 1;\nbox\n{\n  b 2;\n"), 3, "box");
    // Unterminated list.
    expectError(parseError("a 1;\nmin (0 0\n 0\n"), 2, "min");
    // A ';' inside a list.
    expectError(parseError("a 1;\nmin (0 0 0;\n"), 2, "min");
    // Unterminated comment and string.
    EXPECT_TRUE(contains(parseError("a 1;\n/* never closed\nb 2;\n"), "system/controlDict:2: "));
    EXPECT_TRUE(contains(parseError("a 1;\nb \"abc;\nc 2;\n"), "system/controlDict:2: "));
    // Missing ';' at end of file.
    const std::string eof = parseError("a 1;\nb 2\n");
    expectError(eof, 2, "b");
    EXPECT_TRUE(contains(eof, "';'")) << eof;
    // A missing ';' detected at the next sub-dictionary or closing brace.
    expectError(parseError("a 1\nb { c 1; }\n"), 1, "a");
    expectError(parseError("s\n{\n  a 1\n}\n"), 3, "a");
    // '}' without '{'.
    expectError(parseError("a 1;\n}\n"), 2);
    // ')' without '('.
    expectError(parseError("a 1 );\n"), 1, "a");
    // An entry with no value.
    const std::string empty = parseError("a 1;\n\nb ;\n");
    expectError(empty, 3, "b");
    EXPECT_TRUE(contains(empty, "no value")) << empty;
    // Duplicate keys in the same dictionary (but the same key in different dictionaries is fine).
    const std::string duplicate = parseError("a 1;\nb 2;\na 3;\n");
    expectError(duplicate, 3, "a");
    EXPECT_TRUE(contains(duplicate, "line 1")) << duplicate;
    EXPECT_NO_THROW(parse("a 1; s { a 2; }"));
    expectError(parseError("s\n{\n a 1;\n a 2;\n}\n"), 4, "a");
    // Something that is not a keyword where a keyword belongs.
    expectError(parseError("a 1;\n(1 2);\n"), 2);
    expectError(parseError("a 1;;\n"), 1);
}

TEST(Dictionary, MissingFileNamesThePath) {
    const std::string path = "/tmp/sph-no-such-dir/system/controlDict";
    const std::string message = errorOf([&] { Dictionary::readFile(path); });
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_TRUE(contains(errorOf([&] { Dictionary::readFile("/tmp"); }), "/tmp: ")) << "a directory";
}

TEST(Dictionary, ReadFile) {
    const std::string path = testing::TempDir() + "sphTestDictionary";
    {
        std::ofstream out(path);
        out << Dictionary::header("constant", "transportProperties") << "nu 1e-6;\nrho\n";
    }
    const std::string message = errorOf([&] { Dictionary::readFile(path); });
    EXPECT_EQ(message.rfind(path + ":14: ", 0), 0u) << message;
    {
        std::ofstream out(path);
        out << Dictionary::header("constant", "transportProperties") << "nu 1e-6;\n";
    }
    const Dictionary d = Dictionary::readFile(path);
    EXPECT_EQ(d.fileName(), path);
    EXPECT_DOUBLE_EQ(d.scalar("nu"), 1e-6);
    std::remove(path.c_str());
}

TEST(Dictionary, HeaderRoundTrip) {
    const std::string text = Dictionary::header("system", "controlDict");
    EXPECT_TRUE(contains(text, "FoamFile\n{\n    format      ascii;\n    class       dictionary;\n"
                               "    location    \"system\";\n    object      controlDict;\n}\n"))
        << text;
    const Dictionary d = parse(text);
    EXPECT_TRUE(d.keys().empty());
    EXPECT_NO_THROW(d.checkKeys({}));
    const Dictionary& foam = d.subDict("FoamFile");
    EXPECT_EQ(foam.word("format"), "ascii");
    EXPECT_EQ(foam.word("class"), "dictionary");
    EXPECT_EQ(foam.word("location"), "system");
    EXPECT_EQ(foam.word("object"), "controlDict");
    EXPECT_EQ(foam.tokens("location").at(0).kind, sph::Token::String);
}

TEST(Dictionary, EmptyTextIsAnEmptyDictionary) {
    const Dictionary d = parse("  // nothing here\n");
    EXPECT_TRUE(d.keys().empty());
    EXPECT_FALSE(d.found("a"));
    EXPECT_NO_THROW(d.checkKeys({}));
}

TEST(Dictionary, SingleValueGettersRejectASecondValue) {
    // Two words where one is expected (a slip of the fingers found by the fuzz test) is an error naming
    // the line and the keyword and quoting both, whichever getter reads it.
    const Dictionary d = parse("\napplication sphSoartFrom latestTime;\nx 1 2;\nb on off;\nv (1 2) (3 4);\nl (a) b;\n");
    const std::string word = errorOf([&] { d.word("application"); });
    EXPECT_EQ(word, "system/controlDict:2: keyword 'application': expected a word, got 'sphSoartFrom latestTime'");
    expectError(errorOf([&] { d.word("application", {"sphSoartFrom"}); }), 2, "application");
    expectError(errorOf([&] { d.scalar("x"); }), 3, "x");
    expectError(errorOf([&] { d.positiveScalar("x"); }), 3, "x");
    expectError(errorOf([&] { d.integer("x"); }), 3, "x");
    expectError(errorOf([&] { d.boolean("b", false); }), 4, "b");
    expectError(errorOf([&] { d.vector("v", 2); }), 5, "v");
    expectError(errorOf([&] { d.scalarList("v"); }), 5, "v");
    expectError(errorOf([&] { d.wordList("l"); }), 6, "l");
}

TEST(Dictionary, NumbersOutOfRangeAreRejectedWhereWritten) {
    // strtod reads 1e400 as inf and 1e-400 as 0: both are errors at their line, whichever reader would
    // have asked for them (some read the tokens themselves).
    const std::string overflow = parseError("a 1;\nb 1e400;\n");
    EXPECT_EQ(overflow, "system/controlDict:2: keyword 'b': number '1e400' is out of range: "
                        "a double holds 0 and magnitudes from 4.9e-324 to 1.8e308");
    expectError(parseError("a\n(1 -1e400);\n"), 2, "a");
    expectError(parseError("s { t ((0 1) (1 1e-400)); }\n"), 1, "t");
    const Dictionary d = parse("a 1e308; b -1.7e308; c 0e-400; d 4e-320; e 0.000e999;");
    EXPECT_DOUBLE_EQ(d.scalar("a"), 1e308);
    EXPECT_DOUBLE_EQ(d.scalar("b"), -1.7e308);
    EXPECT_EQ(d.scalar("c"), 0.0);
    EXPECT_GT(d.scalar("d"), 0.0);  // a subnormal double, but a double
    EXPECT_EQ(d.scalar("e"), 0.0);
}

TEST(Dictionary, TextMustBeUtf8WithoutControlCharacters) {
    // Each is an error at its line, comments included: a message never quotes bytes a terminal cannot
    // show, and no NUL cuts it short.
    const std::string nul = parseError(std::string("a 1;\nb x\0y;\n", 12));
    EXPECT_EQ(nul, "system/controlDict:2: NUL byte (0x00) in the text: is this a binary file?");
    const std::string latin1 = parseError("a 1;\n// 20 \xB0""C\nb 2;\n");
    EXPECT_EQ(latin1, "system/controlDict:2: byte 0xB0 is not UTF-8 text: save the file as UTF-8 (or ASCII)");
    expectError(parseError("a\x01 1;\n"), 1);
    expectError(parseError("a 1;\n\nb \xC0\xAF;\n"), 3);       // an overlong '/'
    expectError(parseError("b \xED\xA0\x80;\n"), 1);           // a surrogate
    expectError(parseError("b \xF4\x90\x80\x80;\n"), 1);       // above U+10FFFF
    expectError(parseError("b \xE2\x82;\n"), 1);               // a sequence cut short
    // UTF-8 itself is text, and a byte order mark at the start is skipped.
    const Dictionary d = parse("\xEF\xBB\xBF" "a 1; // 20 \xC2\xB0""C\nname \"\xCE\xBB \xF0\x9F\x8C\x8A\";\n");
    EXPECT_DOUBLE_EQ(d.scalar("a"), 1.0);
    EXPECT_EQ(d.word("name"), "\xCE\xBB \xF0\x9F\x8C\x8A");
    EXPECT_EQ(d.lineOf("name"), 2);
}

TEST(Dictionary, HeaderEntriesAreChecked) {
    // Nothing reads FoamFile's entries, so the parser checks them: one value each, OpenFOAM's keywords,
    // and format ascii.
    const std::string header = "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
                               "    note \"a note\";\n    location \"system\";\n    object controlDict;\n}\n";
    EXPECT_NO_THROW(parse(header + "a 1;\n"));
    EXPECT_NO_THROW(parse("FoamFile { object controlDict; }\n"));
    const std::string two = parseError("FoamFile\n{\n    format ascii startTime;\n}\n");
    expectError(two, 3, "format");
    EXPECT_TRUE(contains(two, "got 'ascii startTime'")) << two;
    expectError(parseError("FoamFile\n{\n    format binary;\n}\n"), 3, "format");
    expectError(parseError("FoamFile\n{\n    object (a b);\n}\n"), 3, "object");
    expectError(parseError("FoamFile\n{\n    colour red;\n}\n"), 3, "colour");
    expectError(parseError("\nFoamFile dictionary;\n"), 2, "FoamFile");
}
