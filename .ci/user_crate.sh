#!/usr/bin/env bash
# The README's library snippet as a user runs it: a new crate outside the checkout that depends
# on it by path, the snippet as its main.rs, built and run from the crate's own directory (no
# robots/ there). Fails if the snippet needs anything the README does not tell the user to add.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/my_robot/src"
cat > "$work/my_robot/Cargo.toml" <<TOML
[package]
name = "my_robot"
version = "0.1.0"
edition = "2024"

[dependencies]
urdyn = { path = "$repo" }

# The workspace's test profile (its crates at opt-level 1 with line tables, the other
# dependencies at 2 without), so what CI has just built for \`cargo test\` is reused from its
# target directory instead of rebuilt: outside their workspace the urdyn crates match "*",
# so each is named.
[profile.dev]
opt-level = 1
debug = "line-tables-only"
[profile.dev.package."*"]
opt-level = 2
debug = false
TOML
for c in urdyn urdyn-spatial urdyn-model urdyn-urdf urdyn-algorithms urdyn-reference urdyn-codegen; do
    printf '[profile.dev.package.%s]\nopt-level = 1\ndebug = "line-tables-only"\n' "$c" \
        >> "$work/my_robot/Cargo.toml"
done
# The first rust block under "### Library".
awk '/^### Library/{lib=1} lib&&/^```rust/{on=1;next} on&&/^```/{exit} on{print}' "$repo/README.md" \
    > "$work/my_robot/src/main.rs"
test -s "$work/my_robot/src/main.rs"
# The checkout's lock file pins the same versions the workspace is tested with.
cp "$repo/Cargo.lock" "$work/my_robot/Cargo.lock"
cd "$work/my_robot"
CARGO_TARGET_DIR="$repo/target" cargo run --quiet > "$work/out.txt"
grep -q "M q̈ + C q̇ + g − RNEA" "$work/out.txt"
grep -q "mass matrix M(q)" "$work/out.txt" || { cat "$work/out.txt"; exit 1; }
echo "user crate: README snippet built and ran outside the checkout"
