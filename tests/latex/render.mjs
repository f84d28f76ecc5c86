// Renders `urdyn derive --latex` (numeric and --symbolic) of every file given with KaTeX,
// throwing on any parse error or strict-mode complaint, and checks that the whole output is
// one `align*` environment. Also renders a copy of the first file whose link names hold every
// LaTeX special character. Usage: node render.mjs URDYN FILE.urdf...
// Files whose --symbolic form does not exist (a 3-DoF planar joint) are rendered numerically
// only; a file urdyn refuses altogether is an error (so CI leaves out acrobot_tilted.urdf, which
// is not planar on purpose).
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import katex from "katex";

const [urdyn, ...files] = process.argv.slice(2);
if (!urdyn || files.length === 0) {
  console.error("usage: node render.mjs URDYN FILE.urdf...");
  process.exit(2);
}

function derive(file, symbolic) {
  const args = ["derive", file, "--latex", ...(symbolic ? ["--symbolic"] : [])];
  try {
    return execFileSync(urdyn, args, { encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });
  } catch (e) {
    throw new Error(`${urdyn} ${args.join(" ")} failed: ${e.stderr}`);
  }
}

function check(label, tex) {
  const body = tex.replace(/\n$/, "");
  if (!body.startsWith("\\begin{align*}\n") || !body.endsWith("\n\\end{align*}")) {
    throw new Error(`${label}: the output is not exactly one align* environment:\n${tex}`);
  }
  if ((body.match(/\\begin\{align\*\}/g) || []).length !== 1) {
    throw new Error(`${label}: more than one align* environment`);
  }
  katex.renderToString(body, { displayMode: true, throwOnError: true, strict: "error" });
}

const tmp = mkdtempSync(join(tmpdir(), "urdyn-latex-"));
let rendered = 0;
try {
  const special = join(tmp, "special_names.urdf");
  // Every link and joint name of the first file gets LaTeX's special characters.
  const hostile = "a&amp;b_%#{x}~^\\y$";
  writeFileSync(
    special,
    readFileSync(files[0], "utf8").replace(
      /\b(name|link|joint)="([^"]+)"/g,
      (_, attr, n) => `${attr}="${n}${hostile}"`,
    ),
  );
  for (const file of [...files, special]) {
    for (const symbolic of [false, true]) {
      const tex = derive(file, symbolic);
      check(`${file}${symbolic ? " --symbolic" : ""}`, tex);
      rendered += 1;
    }
  }
} finally {
  rmSync(tmp, { recursive: true, force: true });
}
console.log(`KaTeX rendered ${rendered} derive --latex outputs of ${files.length + 1} files`);
