// Fixture of tests/CMakeLists.txt's layout.function_sizes test (scripts/function_sizes.py):
// exactly one function over 80 lines, tooLong (81); the others are 80 or less however their
// braces are spread. Never compiled.
#include <string>

namespace fixture {

int atTheLimit() {
  int x0 = 0;
  int x1 = 1;
  int x2 = 2;
  int x3 = 3;
  int x4 = 4;
  int x5 = 5;
  int x6 = 6;
  int x7 = 7;
  int x8 = 8;
  int x9 = 9;
  int x10 = 10;
  int x11 = 11;
  int x12 = 12;
  int x13 = 13;
  int x14 = 14;
  int x15 = 15;
  int x16 = 16;
  int x17 = 17;
  int x18 = 18;
  int x19 = 19;
  int x20 = 20;
  int x21 = 21;
  int x22 = 22;
  int x23 = 23;
  int x24 = 24;
  int x25 = 25;
  int x26 = 26;
  int x27 = 27;
  int x28 = 28;
  int x29 = 29;
  int x30 = 30;
  int x31 = 31;
  int x32 = 32;
  int x33 = 33;
  int x34 = 34;
  int x35 = 35;
  int x36 = 36;
  int x37 = 37;
  int x38 = 38;
  int x39 = 39;
  int x40 = 40;
  int x41 = 41;
  int x42 = 42;
  int x43 = 43;
  int x44 = 44;
  int x45 = 45;
  int x46 = 46;
  int x47 = 47;
  int x48 = 48;
  int x49 = 49;
  int x50 = 50;
  int x51 = 51;
  int x52 = 52;
  int x53 = 53;
  int x54 = 54;
  int x55 = 55;
  int x56 = 56;
  int x57 = 57;
  int x58 = 58;
  int x59 = 59;
  int x60 = 60;
  int x61 = 61;
  int x62 = 62;
  int x63 = 63;
  int x64 = 64;
  int x65 = 65;
  int x66 = 66;
  int x67 = 67;
  int x68 = 68;
  int x69 = 69;
  int x70 = 70;
  int x71 = 71;
  int x72 = 72;
  int x73 = 73;
  int x74 = 74;
  int x75 = 75;
  int x76 = 76;
  int x77 = 77;
  int x78 = 78;
}

int tooLong(int a,
            int b)
{
  int x0 = 0;
  int x1 = 1;
  int x2 = 2;
  int x3 = 3;
  int x4 = 4;
  int x5 = 5;
  int x6 = 6;
  int x7 = 7;
  int x8 = 8;
  int x9 = 9;
  int x10 = 10;
  int x11 = 11;
  int x12 = 12;
  int x13 = 13;
  int x14 = 14;
  int x15 = 15;
  int x16 = 16;
  int x17 = 17;
  int x18 = 18;
  int x19 = 19;
  int x20 = 20;
  int x21 = 21;
  int x22 = 22;
  int x23 = 23;
  int x24 = 24;
  int x25 = 25;
  int x26 = 26;
  int x27 = 27;
  int x28 = 28;
  int x29 = 29;
  int x30 = 30;
  int x31 = 31;
  int x32 = 32;
  int x33 = 33;
  int x34 = 34;
  int x35 = 35;
  int x36 = 36;
  int x37 = 37;
  int x38 = 38;
  int x39 = 39;
  int x40 = 40;
  int x41 = 41;
  int x42 = 42;
  int x43 = 43;
  int x44 = 44;
  int x45 = 45;
  int x46 = 46;
  int x47 = 47;
  int x48 = 48;
  int x49 = 49;
  int x50 = 50;
  int x51 = 51;
  int x52 = 52;
  int x53 = 53;
  int x54 = 54;
  int x55 = 55;
  int x56 = 56;
  int x57 = 57;
  int x58 = 58;
  int x59 = 59;
  int x60 = 60;
  int x61 = 61;
  int x62 = 62;
  int x63 = 63;
  int x64 = 64;
  int x65 = 65;
  int x66 = 66;
  int x67 = 67;
  int x68 = 68;
  int x69 = 69;
  int x70 = 70;
  int x71 = 71;
  int x72 = 72;
  int x73 = 73;
  int x74 = 74;
  int x75 = 75;
  int x76 = 76;
  int x77 = 77;
  int x78 = 78;
  int x79 = 79;
}

struct Widget {
  Widget(int a)
      : v_{a}, s_{"{{{"} {  // braces of the initializer list are not the body's
  int x0 = 0;
  int x1 = 1;
  int x2 = 2;
  int x3 = 3;
  int x4 = 4;
  int x5 = 5;
  int x6 = 6;
  int x7 = 7;
  int x8 = 8;
  int x9 = 9;
  int x10 = 10;
  int x11 = 11;
  int x12 = 12;
  int x13 = 13;
  int x14 = 14;
  int x15 = 15;
  int x16 = 16;
  int x17 = 17;
  int x18 = 18;
  int x19 = 19;
  int x20 = 20;
  int x21 = 21;
  int x22 = 22;
  int x23 = 23;
  int x24 = 24;
  int x25 = 25;
  int x26 = 26;
  int x27 = 27;
  int x28 = 28;
  int x29 = 29;
  int x30 = 30;
  int x31 = 31;
  int x32 = 32;
  int x33 = 33;
  int x34 = 34;
  int x35 = 35;
  int x36 = 36;
  int x37 = 37;
  int x38 = 38;
  int x39 = 39;
  int x40 = 40;
  int x41 = 41;
  int x42 = 42;
  int x43 = 43;
  int x44 = 44;
  int x45 = 45;
  int x46 = 46;
  int x47 = 47;
  int x48 = 48;
  int x49 = 49;
  int x50 = 50;
  int x51 = 51;
  int x52 = 52;
  int x53 = 53;
  int x54 = 54;
  int x55 = 55;
  int x56 = 56;
  int x57 = 57;
  int x58 = 58;
  int x59 = 59;
  int x60 = 60;
  int x61 = 61;
  int x62 = 62;
  int x63 = 63;
  int x64 = 64;
  int x65 = 65;
  int x66 = 66;
  int x67 = 67;
  int x68 = 68;
  int x69 = 69;
  int x70 = 70;
  int x71 = 71;
  int x72 = 72;
  int x73 = 73;
  int x74 = 74;
  int x75 = 75;
  int x76 = 76;
  int x77 = 77;
  int x78 = 78;
  }
  int v_;
  std::string s_;
};

const char* braces() {
  /* { { { */
  return "}}}";  // }
}

}  // namespace fixture
