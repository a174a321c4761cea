// `rivulet comp --layers cryptomatte` read back by tools no one here wrote (exrheader, oiiotool,
// OpenImageIO's Python module): the CryptoDrops channels and metadata of the Cryptomatte
// specification, and ids that decode, with the specification's hashing done again in Python, to
// the drop ids of `rivulet sim --points`.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "shell_run.h"
#include "tool_output.h"

namespace rivulet::test {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;

// A still, vertical 0.1 m pane with three drops of different sizes, simulated for one frame,
// and a grey 128 x 128 plate the pane fills.
const char* const kScene =
    "cat > c.yaml <<'EOF'\n"
    "seed: 3\ntime: { fps: 24, substeps: 4 }\n"
    "pane: { width_m: 0.1, height_m: 0.1, tilt_deg: 0, drops_side: far }\n"
    "surface: { advancing_deg: 61, receding_deg: 59, aff: 5.0, roughness: 0.0, grid: [10, 10] }\n"
    "rain: { rate_mm_h: 0 }\nwind: { vector_m_s: [0, 0] }\nenvironment: { humidity: 1.0 }\n"
    "drops:\n"
    "  - { x_m: 0.025, y_m: 0.07, volume_ul: 8 }\n"
    "  - { x_m: 0.07, y_m: 0.06, volume_ul: 5 }\n"
    "  - { x_m: 0.05, y_m: 0.025, volume_ul: 3 }\n"
    "EOF\n"
    "rivulet sim --config c.yaml --frames 1 --aov a.####.exr --points p.####.csv "
    "--resolution 128x128 -q\n"
    "oiiotool --pattern constant:color=0.18,0.18,0.18 128x128 3 -d half -o plate.0001.exr\n";

// The specification's hashing (MurmurHash3_x86_32, seed 0, exponent 0/255 moved) in Python.
const char* const kSpecHash =
    "import struct\n"
    "def mm3(data, seed=0):\n"
    "    m = 0xffffffff; h = seed; n = len(data)\n"
    "    rot = lambda x, r: ((x << r) | (x >> (32 - r))) & m\n"
    "    def mix(k): return (rot((k * 0xcc9e2d51) & m, 15) * 0x1b873593) & m\n"
    "    for i in range(0, n - n % 4, 4):\n"
    "        h = (rot(h ^ mix(int.from_bytes(data[i:i + 4], 'little')), 13) * 5 + 0xe6546b64) & m\n"
    "    if n % 4: h ^= mix(int.from_bytes(data[n - n % 4:], 'little'))\n"
    "    h ^= n\n"
    "    for s, c in ((16, 0x85ebca6b), (13, 0xc2b2ae35)): h = ((h ^ (h >> s)) * c) & m\n"
    "    return h ^ (h >> 16)\n"
    "def crypto_bits(name):\n"
    "    h = mm3(name.encode())\n"
    "    e = (h >> 23) & 255\n"
    "    return h ^ (1 << 23) if e in (0, 255) else h\n"
    "def crypto_float(name): return struct.unpack('<f', struct.pack('<I', crypto_bits(name)))[0]\n"
    "assert mm3(b'') == 0 and mm3(b'hello') == 0x248bfa47 and crypto_bits('bunny') == 0x13851a76\n";

TEST(CompCryptomatte, IdLayerDecodesToTheSimsDropIds) {
  const TempDir dir("comp-crypto");
  const ShellResult r = run_shell(
      std::string(kScene) +
          "rivulet comp --plate plate.####.exr --plate-colorspace ACEScg --aov a.####.exr "
          "--out o.####.exr --layers cryptomatte -q\n"
          "/usr/bin/python3 - <<'EOF'\n" +
          kSpecHash +
          "import csv, json, numpy as np, OpenImageIO as oiio\n"
          "drops = list(csv.DictReader(open('p.0001.csv')))\n"
          "ids = {int(d['id']) for d in drops}\n"
          "inp = oiio.ImageInput.open('o.0001.exr'); spec = inp.spec()\n"
          "names = list(spec.channelnames); px = inp.read_image(oiio.FLOAT); inp.close()\n"
          "key = '%08x' % mm3(b'CryptoDrops')\n"
          "print('key', spec.getattribute('cryptomatte/' + key[:7] + '/name'))\n"
          "manifest = json.loads(spec.getattribute('cryptomatte/' + key[:7] + '/manifest'))\n"
          "print('manifest', manifest == {'drop %d' % i: '%08x' % crypto_bits('drop %d' % i) "
          "for i in ids})\n"
          "ch = lambda n: px[:, :, names.index(n)]\n"
          "layers = [('CryptoDrops00.R', 'CryptoDrops00.G'), ('CryptoDrops00.B', "
          "'CryptoDrops00.A'), ('CryptoDrops01.R', 'CryptoDrops01.G'), ('CryptoDrops01.B', "
          "'CryptoDrops01.A')]\n"
          "by_float = {crypto_float('drop %d' % i): i for i in ids}\n"
          "seen = set(); total = np.zeros(px.shape[:2])\n"
          "for idc, cov in layers:\n"
          "    i, c = ch(idc), ch(cov); total += c\n"
          "    seen |= {by_float.get(float(v), -1) for v in np.unique(i[c > 0])}\n"
          "print('decoded', seen == ids, len(ids))\n"
          "print('sum', total.max() <= 1 + 1e-6, total.max() > 0.99)\n"
          "ok = True\n"
          "for d in drops:\n"
          "    x = int(float(d['x_m']) / 0.1 * 128); y = int((0.1 - float(d['y_m'])) / 0.1 * 128)\n"
          "    ok &= by_float.get(float(ch('CryptoDrops00.R')[y, x])) == int(d['id'])\n"
          "    ok &= ch('CryptoDrops00.G')[y, x] > 0.99\n"
          "print('centres', ok)\n"
          "print('dry', ch('CryptoDrops00.G')[2, 2] == 0 and ch('CryptoDrops00.R')[2, 2] == 0)\n"
          "EOF\n",
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("key CryptoDrops\n"));
  EXPECT_THAT(r.output, HasSubstr("manifest True\n"));
  EXPECT_THAT(r.output, HasSubstr("decoded True 3\n"));
  EXPECT_THAT(r.output, HasSubstr("sum True True\n"));
  EXPECT_THAT(r.output, HasSubstr("centres True\n"));
  EXPECT_THAT(r.output, HasSubstr("dry True\n"));
}

TEST(CompCryptomatte, ExrheaderAndOiiotoolReadTheLayer) {
  const TempDir dir("comp-crypto-tools");
  const ShellResult r = run_shell(
      std::string(kScene) +
          "rivulet comp --plate plate.####.exr --plate-colorspace ACEScg --aov a.####.exr "
          "--out o.####.exr --layers cryptomatte -q\n"
          "exrheader o.0001.exr\n"
          "oiiotool -v --info o.0001.exr\n"
          "oiiotool o.0001.exr --ch CryptoDrops00.G,CryptoDrops01.G --chsum --printstats\n",
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  expect_exr_channels(r.output,
                      {"CryptoDrops00.R", "CryptoDrops00.G", "CryptoDrops00.B", "CryptoDrops00.A",
                       "CryptoDrops01.R", "CryptoDrops01.A"},
                      "32-bit floating-point");
  EXPECT_THAT(r.output, HasSubstr("R, 16-bit floating-point"));  // the beauty stays half
  EXPECT_THAT(r.output,
              ContainsRegex("cryptomatte/[0-9a-f]{7}/name \\(type string\\): \"CryptoDrops\""));
  EXPECT_THAT(r.output, ContainsRegex("cryptomatte/[0-9a-f]{7}/hash \\(type string\\): "
                                      "\"MurmurHash3_32\""));
  EXPECT_THAT(r.output, ContainsRegex("cryptomatte/[0-9a-f]{7}/conversion \\(type string\\): "
                                      "\"uint32_to_float32\""));
  EXPECT_THAT(r.output, ContainsRegex("cryptomatte/[0-9a-f]{7}/manifest: \"\\{\\\\?\"drop "));
  EXPECT_THAT(r.output, HasSubstr("Max: 1.0"));  // the coverages' sum over ranks 0 and 2
}

}  // namespace
}  // namespace rivulet::test
