//! The page and its assets, embedded in the binary (`viewer/assets/`; the vendored three.js
//! bundle and KaTeX are built by `viewer/build-vendor.sh` from pinned npm packages and
//! committed, so building urdyn needs no npm and no network). Served under `/assets/` by
//! exact name: nothing here touches the file system.

macro_rules! asset {
    ($path:literal, $mime:literal) => {
        (
            $path,
            $mime,
            include_bytes!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/viewer/assets/",
                $path
            )) as &[u8],
        )
    };
}

/// (path under `/assets/`, content type, bytes).
const ASSETS: &[(&str, &str, &[u8])] = &[
    asset!("index.html", "text/html; charset=utf-8"),
    asset!("app.js", "text/javascript; charset=utf-8"),
    asset!("style.css", "text/css; charset=utf-8"),
    asset!("vendor/three-bundle.js", "text/javascript; charset=utf-8"),
    asset!("vendor/three-LICENSE.txt", "text/plain; charset=utf-8"),
    asset!(
        "vendor/katex/katex.min.js",
        "text/javascript; charset=utf-8"
    ),
    asset!("vendor/katex/katex.min.css", "text/css; charset=utf-8"),
    asset!("vendor/katex/LICENSE.txt", "text/plain; charset=utf-8"),
    asset!("vendor/katex/fonts/KaTeX_AMS-Regular.woff2", "font/woff2"),
    asset!(
        "vendor/katex/fonts/KaTeX_Caligraphic-Bold.woff2",
        "font/woff2"
    ),
    asset!(
        "vendor/katex/fonts/KaTeX_Caligraphic-Regular.woff2",
        "font/woff2"
    ),
    asset!("vendor/katex/fonts/KaTeX_Fraktur-Bold.woff2", "font/woff2"),
    asset!(
        "vendor/katex/fonts/KaTeX_Fraktur-Regular.woff2",
        "font/woff2"
    ),
    asset!("vendor/katex/fonts/KaTeX_Main-Bold.woff2", "font/woff2"),
    asset!(
        "vendor/katex/fonts/KaTeX_Main-BoldItalic.woff2",
        "font/woff2"
    ),
    asset!("vendor/katex/fonts/KaTeX_Main-Italic.woff2", "font/woff2"),
    asset!("vendor/katex/fonts/KaTeX_Main-Regular.woff2", "font/woff2"),
    asset!(
        "vendor/katex/fonts/KaTeX_Math-BoldItalic.woff2",
        "font/woff2"
    ),
    asset!("vendor/katex/fonts/KaTeX_Math-Italic.woff2", "font/woff2"),
    asset!(
        "vendor/katex/fonts/KaTeX_SansSerif-Bold.woff2",
        "font/woff2"
    ),
    asset!(
        "vendor/katex/fonts/KaTeX_SansSerif-Italic.woff2",
        "font/woff2"
    ),
    asset!(
        "vendor/katex/fonts/KaTeX_SansSerif-Regular.woff2",
        "font/woff2"
    ),
    asset!(
        "vendor/katex/fonts/KaTeX_Script-Regular.woff2",
        "font/woff2"
    ),
    asset!("vendor/katex/fonts/KaTeX_Size1-Regular.woff2", "font/woff2"),
    asset!("vendor/katex/fonts/KaTeX_Size2-Regular.woff2", "font/woff2"),
    asset!("vendor/katex/fonts/KaTeX_Size3-Regular.woff2", "font/woff2"),
    asset!("vendor/katex/fonts/KaTeX_Size4-Regular.woff2", "font/woff2"),
    asset!(
        "vendor/katex/fonts/KaTeX_Typewriter-Regular.woff2",
        "font/woff2"
    ),
];

/// The asset at `path` (after `/assets/`): its content type and bytes.
pub fn get(path: &str) -> Option<(&'static str, &'static [u8])> {
    ASSETS
        .iter()
        .find(|(p, _, _)| *p == path)
        .map(|(_, mime, bytes)| (*mime, *bytes))
}

/// The page.
pub fn index() -> &'static [u8] {
    get("index.html").expect("embedded").1
}

/// The page with `<base href="BASE">` first in its head, so that everything it loads by a
/// relative URL carries the token's path prefix (`BASE` is urdyn's own: `/t/` and hex).
pub fn index_with_base(base: &str) -> Vec<u8> {
    let page = String::from_utf8_lossy(index());
    page.replacen("<head>", &format!("<head>\n<base href=\"{base}\">"), 1)
        .into_bytes()
}
