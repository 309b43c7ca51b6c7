// `npm run vendor`: copies the pinned plotting library's built files and licences from
// node_modules (after `npm ci`) into vendor/, which is committed and embedded by the C++ build.
// plot.umd.min.js bundles interval-tree-1d, binary-search-bounds and isoformat, and reads d3
// from the global that d3.min.js defines.
import fs from "node:fs";

const files = [
  ["node_modules/d3/dist/d3.min.js", "vendor/d3.min.js"],
  ["node_modules/d3/LICENSE", "vendor/LICENSE.d3"],
  ["node_modules/@observablehq/plot/dist/plot.umd.min.js", "vendor/plot.umd.min.js"],
  ["node_modules/@observablehq/plot/LICENSE", "vendor/LICENSE.plot"],
  ["node_modules/interval-tree-1d/LICENSE", "vendor/LICENSE.interval-tree-1d"],
  ["node_modules/isoformat/LICENSE", "vendor/LICENSE.isoformat"],
  ["node_modules/binary-search-bounds/LICENSE", "vendor/LICENSE.binary-search-bounds"],
  // Bundled inside d3.min.js beside the d3-* modules (covered by LICENSE.d3):
  ["node_modules/internmap/LICENSE", "vendor/LICENSE.internmap"],
  ["node_modules/delaunator/LICENSE", "vendor/LICENSE.delaunator"],
  ["node_modules/robust-predicates/LICENSE", "vendor/LICENSE.robust-predicates"],
];
fs.mkdirSync("vendor", { recursive: true });
for (const [from, to] of files) {
  fs.copyFileSync(from, to);
  console.log(`${to}: ${fs.statSync(to).size} bytes`);
}
