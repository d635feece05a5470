//! Structure-aware mutation of the text inputs symdyn reads, shared by the libFuzzer
//! targets (their `fuzz_mutator!`) and the stable smoke test (`compiler/tests/fuzz_smoke.rs`,
//! which includes this file by path).
//!
//! A mutation is one to four token-level edits of a seed: numbers swapped for NaN, infinities,
//! `-0`, `1e308`, values at the front ends' bounds or joint counts around the model's limits; lines duplicated, dropped, moved
//! or re-indented; YAML keys renamed and values replaced (nested aliases included); YAML list items
//! (links) repeated; XML elements dropped, duplicated, renamed or moved, attributes dropped,
//! duplicated, renamed or given other values (another link's name, a malformed vector); JSON
//! objects duplicated and arrays lengthened; CSV items replaced; truncation. It depends on
//! nothing but `std` and is deterministic in its seed.

/// Which grammar a mutation should respect (mostly).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Syntax {
    /// A DH model file in YAML.
    Yaml,
    /// A URDF (XML) file.
    Urdf,
    /// A `--states` JSON file.
    Json,
    /// A `--q`/`--qd`/`--qdd` list.
    Csv,
}

impl Syntax {
    /// A model file's syntax as `symdyn` decides it by content: URDF when the text starts
    /// with `<`, DH YAML otherwise.
    pub fn of_model(data: &[u8]) -> Syntax {
        if data.trim_ascii_start().starts_with(b"<") { Syntax::Urdf } else { Syntax::Yaml }
    }
}

/// SplitMix64: small, fast, and the same everywhere.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n` (0 when `n` is 0).
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 { 0 } else { (self.next_u64() % n as u64) as usize }
    }

    /// True with probability `1/n`.
    pub fn one_in(&mut self, n: usize) -> bool {
        self.below(n) == 0
    }

    /// A random element (`None` for an empty slice).
    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> Option<&'a T> {
        if items.is_empty() { None } else { items.get(self.below(items.len())) }
    }
}

/// The keys of the DH model format (`compiler/src/frontend/dh.rs`: TOP, LINK, MOTOR,
/// FRICTION, LIMITS, and the pose, inertial, friction-pair, cull and coupling keys).
pub const YAML_KEYS: &[&str] = &[
    "name",
    "description",
    "convention",
    "gravity",
    "base",
    "tool",
    "links",
    "coupling",
    "cull",
    "payload",
    "joint",
    "a",
    "alpha",
    "d",
    "theta",
    "parent",
    "gamma",
    "b",
    "flip",
    "mass",
    "com",
    "inertia",
    "motor",
    "friction",
    "limits",
    "Jm",
    "G",
    "Km",
    "Rm",
    "Lm",
    "Ki",
    "imax",
    "vmax",
    "encoder",
    "viscous",
    "coulomb",
    "stiction",
    "B",
    "Tc",
    "q",
    "qd",
    "qdd",
    "torque",
    "xyz",
    "rpy",
    "pos",
    "neg",
    "default",
    "joints",
    "G45",
    "G46",
    "G56",
];

/// Values a YAML mapping entry may be given instead of its own.
const YAML_VALUES: &[&str] = &[
    "0",
    "-1",
    "1e308",
    "-1e308",
    "1e-320",
    ".nan",
    ".inf",
    "-.inf",
    "-0",
    "~",
    "null",
    "[]",
    "{}",
    "[0, 0, 0]",
    "[1, 2]",
    "[0, 0, 0, 0]",
    "[1, 1, 1, 0, 0, 0]",
    "[1e308, 1e308, 1e308, 0, 0, 0]",
    "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]",
    "[[1, 2, 0], [0, 1, 0], [0, 0, 1]]",
    "[1, -1, 1, 0, 0, 0]",
    "\"90 deg\"",
    "\"-pi/2\"",
    "\"3*pi/4\"",
    "\"pi/0\"",
    "\"1e308 deg\"",
    "pi",
    "revolute",
    "prismatic",
    "fixed",
    "standard",
    "modified",
    "\"\"",
    "'x'",
    "\"Puma 560!\"",
    "{pos: 1, neg: -1}",
    "{pos: -1, neg: 1}",
    "{q: [-1, 1], qd: 1, qdd: 1, torque: 1}",
    "{q: [1, -1]}",
    "{Jm: 1e-4, G: 50}",
    "{Jm: 1e-4, G: 0}",
    "{xyz: [0, 0, 1], rpy: [0, 0, \"90 deg\"]}",
    "{mass: 1, com: [0, 0, 0], inertia: [1, 1, 1, 0, 0, 0]}",
    "{default: 0.05, joints: {1: 0.1}}",
    "{joints: {0: 0.1}}",
    "{G45: 0, G46: -0.01, G56: -0.18}",
    "&a [1, 2, 3]",
    "*a",
    "&a [*a, *a, *a, *a, *a, *a, *a, *a]",
    "!!str 1",
    "!!binary aGVsbG8=",
    "|\n  text",
    "[",
    "{",
    "\"unterminated",
    "1: 2: 3",
    "- x",
    "? complex key",
];

/// URDF element names (what urdf-rs reads and what the front end looks at).
pub const URDF_ELEMENTS: &[&str] = &[
    "robot",
    "link",
    "joint",
    "inertial",
    "origin",
    "mass",
    "inertia",
    "parent",
    "child",
    "axis",
    "limit",
    "mimic",
    "dynamics",
    "calibration",
    "safety_controller",
    "visual",
    "collision",
    "geometry",
    "box",
    "cylinder",
    "sphere",
    "mesh",
    "capsule",
    "material",
    "color",
    "texture",
];

/// URDF attribute names.
pub const URDF_ATTRIBUTES: &[&str] = &[
    "name",
    "type",
    "xyz",
    "rpy",
    "quat_xyzw",
    "value",
    "ixx",
    "ixy",
    "ixz",
    "iyy",
    "iyz",
    "izz",
    "link",
    "lower",
    "upper",
    "effort",
    "velocity",
    "acceleration",
    "deceleration",
    "jerk",
    "joint",
    "multiplier",
    "offset",
    "damping",
    "friction",
    "version",
    "size",
    "radius",
    "length",
    "filename",
    "scale",
    "rgba",
];

/// Values an XML attribute may be given instead of its own.
const URDF_VALUES: &[&str] = &[
    "",
    "0",
    "-0",
    "1",
    "-1",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1e308",
    "1e400",
    "0 0 0",
    "1 0 0",
    "0 0 1e-13",
    "1e308 1e308 1e308",
    "nan 0 0",
    "inf 0 0",
    "1 2",
    "1 2 3 4",
    "a b c",
    "0,0,0",
    "  1   2   3  ",
    "1.5707963267948966 0 0",
    "3.141592653589793 1.5707963267948966 0",
    "0 0 0 1",
    "0 0 0 0",
    "revolute",
    "continuous",
    "prismatic",
    "fixed",
    "floating",
    "planar",
    "unknown",
    "1.0",
    "1.1",
    "1.2",
    "2.0",
    "&amp;",
    "&#0;",
    "&lt;",
    "x\"y",
];

/// Bits of XML to drop in anywhere.
const URDF_SNIPPETS: &[&str] = &[
    "<",
    ">",
    "/>",
    "</link>",
    "</joint>",
    "</robot>",
    "<link name=\"extra\"/>",
    "<joint name=\"j\" type=\"revolute\"><parent link=\"extra\"/><child link=\"extra\"/></joint>",
    "<mimic joint=\"j\"/>",
    "<!-- c -->",
    "<![CDATA[x]]>",
    "<?xml version=\"1.0\"?>",
    "<!DOCTYPE robot>",
    "&amp;",
    "&#x110000;",
    "&bogus;",
    "&e;",
    "&d;",
];

/// Document type declarations to put before the root element (entities included: the
/// front end allows a DTD).
const URDF_DOCTYPES: &[&str] = &[
    "<!DOCTYPE robot>",
    "<!DOCTYPE robot [<!ENTITY e \"1 0 0\">]>",
    "<!DOCTYPE robot [<!ENTITY e \"<link name='e'/>\">]>",
    "<!DOCTYPE robot [<!ENTITY e \"&e;\">]>",
    "<!DOCTYPE robot [<!ENTITY a \"0 0 0 \"><!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;\"><!ENTITY c \"&b;&b;&b;&b;&b;&b;&b;&b;\"><!ENTITY d \"&c;&c;&c;&c;&c;&c;&c;&c;\"><!ENTITY e \"&d;&d;&d;&d;&d;&d;&d;&d;\">]>",
    "<!DOCTYPE robot SYSTEM \"robot.dtd\">",
    "<!DOCTYPE robot [<!ELEMENT robot ANY><!ATTLIST robot name CDATA #REQUIRED>]>",
];

/// Values a JSON value may be given instead of its own.
const JSON_VALUES: &[&str] = &[
    "0",
    "-0",
    "1e308",
    "-1e308",
    "1e400",
    "1e-400",
    "18446744073709551616",
    "-9223372036854775809",
    "0.1e",
    "NaN",
    "Infinity",
    "null",
    "true",
    "\"1\"",
    "\"90 deg\"",
    "[]",
    "[0]",
    "[0, 0]",
    "[0, 0, 0, 0, 0, 0]",
    "[[0]]",
    "{}",
    "{\"q\": []}",
    "{\"q\": [0, 0], \"qd\": [1, 1], \"qdd\": [2, 2]}",
    "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[0]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]",
];

const JSON_KEYS: &[&str] = &["q", "qd", "qdd", "Q", "extra", "", "q\\u0000"];

/// Items a `--q` list may hold instead of its own.
const CSV_ITEMS: &[&str] = &[
    "0",
    "-0",
    "1.5",
    "+5",
    "1e308",
    "1e309",
    "-1e308",
    "5e-324",
    "1e-400",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "infinity",
    "90 deg",
    "90deg",
    "-45 deg",
    "1e308 deg",
    "deg",
    "pi",
    "-pi",
    "pi/2",
    "-pi/2",
    "3*pi/4",
    "2pi",
    "2 * pi / 3",
    "pi/0",
    "pi/-0",
    "1e308*pi",
    "pi/1e-310",
    "- pi",
    "+pi",
    "pipi",
    "pi/",
    "*pi",
    "",
    "   ",
    "0x10",
    "1_000",
    "1,5",
    "\u{0661}",
    "\u{221e}",
    "\u{3c0}/2",
    "90 \u{b0}",
];

/// Numbers to put where a number of a model file was, besides [`NUMBERS`]: at the front
/// ends' bounds and just past them (README.md, "Model files"); within them, nothing the
/// pipeline computes may overflow.
const BOUNDS: &[&str] =
    &["1e3", "-1e4", "10000.000001", "1e6", "1e7", "-1e7", "1e-7", "9.99e-8", "1e9", "1e10"];

/// Numbers to put where a number was.
const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "2",
    "5",
    "6",
    "7",
    "8",
    "12",
    "13",
    "31",
    "32",
    "33",
    "0.5",
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "1e309",
    "5e-324",
    "1e-320",
    "1e-13",
    "4294967296",
    "18446744073709551616",
    "99999999999999999999999999999",
    "NaN",
    "nan",
    "inf",
    "-inf",
    ".nan",
    ".inf",
    "-.inf",
    "1e",
    "1.2.3",
    "--1",
];

/// Applies one to four structure-aware edits to `data` and returns the result, at most
/// `max_len` bytes long.
pub fn mutate(data: &[u8], syntax: Syntax, rng: &mut Rng, max_len: usize) -> Vec<u8> {
    let mut out = data.to_vec();
    let edits = 1 + rng.below(4);
    for _ in 0..edits {
        edit(&mut out, syntax, rng);
        if out.len() > max_len.saturating_mul(2) {
            out.truncate(max_len);
        }
    }
    out.truncate(max_len);
    out
}

fn edit(s: &mut Vec<u8>, syntax: Syntax, rng: &mut Rng) {
    // A third of the edits are generic, the rest know the grammar.
    if rng.one_in(3) {
        return generic(s, syntax, rng);
    }
    match syntax {
        Syntax::Yaml => yaml(s, rng),
        Syntax::Urdf => urdf(s, rng),
        Syntax::Json => json(s, rng),
        Syntax::Csv => csv(s, rng),
    }
}

fn splice(s: &mut Vec<u8>, range: std::ops::Range<usize>, with: &[u8]) {
    let end = range.end.min(s.len());
    let start = range.start.min(end);
    s.splice(start..end, with.iter().copied());
}

/// Where `needle` first occurs in `s`.
fn find(s: &[u8], needle: &[u8]) -> Option<usize> {
    s.windows(needle.len()).position(|w| w == needle)
}

/// Byte ranges of number-like tokens: `[-+.]?digits[.digits][e[-+]digits]`, and the
/// words `nan`/`inf` in any case.
fn numbers(s: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < s.len() {
        let starts = s[i].is_ascii_digit()
            || (matches!(s[i], b'-' | b'+' | b'.')
                && s.get(i + 1).is_some_and(|c| c.is_ascii_digit()));
        let word_start = i == 0 || !s[i - 1].is_ascii_alphanumeric();
        if starts && word_start {
            let start = i;
            i += 1;
            while i < s.len()
                && (s[i].is_ascii_digit()
                    || s[i] == b'.'
                    || s[i] == b'e'
                    || s[i] == b'E'
                    || ((s[i] == b'-' || s[i] == b'+') && matches!(s[i - 1], b'e' | b'E')))
            {
                i += 1;
            }
            out.push((start, i));
        } else {
            i += 1;
        }
    }
    out
}

/// Byte ranges of identifier-like words.
fn words(s: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < s.len() {
        if s[i].is_ascii_alphabetic() || s[i] == b'_' {
            let start = i;
            while i < s.len() && (s[i].is_ascii_alphanumeric() || s[i] == b'_') {
                i += 1;
            }
            out.push((start, i));
        } else {
            i += 1;
        }
    }
    out
}

/// Byte ranges of lines, newline included.
fn lines(s: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = 0;
    for (i, &c) in s.iter().enumerate() {
        if c == b'\n' {
            out.push((start, i + 1));
            start = i + 1;
        }
    }
    if start < s.len() {
        out.push((start, s.len()));
    }
    out
}

fn indent_of(line: &[u8]) -> usize {
    line.iter().take_while(|&&c| c == b' ').count()
}

/// Edits that need no grammar: numbers, lines, indentation, truncation, bytes.
fn generic(s: &mut Vec<u8>, syntax: Syntax, rng: &mut Rng) {
    match rng.below(10) {
        0..=2 => {
            // Swap a number for an interesting one, or bend it.
            let nums = numbers(s);
            let Some(&(a, b)) = rng.pick(&nums) else { return insert_token(s, syntax, rng) };
            let with: Vec<u8> = match rng.below(4) {
                0 => {
                    let mut v = b"-".to_vec();
                    v.extend_from_slice(&s[a..b]);
                    v
                }
                1 => {
                    let mut v = s[a..b].to_vec();
                    v.extend_from_slice(
                        rng.pick(&[&b"e300"[..], b"e-300", b"000000", b"9"]).unwrap_or(&&b""[..]),
                    );
                    v
                }
                2 if matches!(syntax, Syntax::Yaml | Syntax::Urdf) => {
                    rng.pick(BOUNDS).unwrap_or(&"0").as_bytes().to_vec()
                }
                _ => rng.pick(NUMBERS).unwrap_or(&"0").as_bytes().to_vec(),
            };
            splice(s, a..b, &with);
        }
        3 | 4 => {
            // Duplicate, drop, swap or move lines.
            let ls = lines(s);
            if ls.is_empty() {
                return insert_token(s, syntax, rng);
            }
            let i = rng.below(ls.len());
            let (a, b) = ls[i];
            match rng.below(4) {
                0 => {
                    let line = s[a..b].to_vec();
                    let times = 1 + rng.below(3);
                    for _ in 0..times {
                        splice(s, b..b, &line);
                    }
                }
                1 => splice(s, a..b, &[]),
                2 => {
                    let j = rng.below(ls.len());
                    let (c, d) = ls[j];
                    if (c, d) != (a, b) {
                        let (first, second) =
                            if a < c { ((a, b), (c, d)) } else { ((c, d), (a, b)) };
                        let one = s[first.0..first.1].to_vec();
                        let two = s[second.0..second.1].to_vec();
                        splice(s, second.0..second.1, &one);
                        splice(s, first.0..first.1, &two);
                    }
                }
                _ => {
                    let line = s[a..b].to_vec();
                    splice(s, a..b, &[]);
                    let ls = lines(s);
                    let at = rng.pick(&ls).map_or(0, |&(c, _)| c);
                    splice(s, at..at, &line);
                }
            }
        }
        5 => {
            // Change a line's indentation.
            let ls = lines(s);
            let Some(&(a, b)) = rng.pick(&ls) else { return };
            let ind = indent_of(&s[a..b]);
            let with: Vec<u8> = match rng.below(5) {
                0 => vec![b' '; ind + 1],
                1 => vec![b' '; ind + 2],
                2 => vec![b' '; ind.saturating_sub(1)],
                3 => vec![b' '; ind.saturating_sub(2)],
                _ => b"\t".to_vec(),
            };
            splice(s, a..a + ind, &with);
        }
        6 => {
            // Truncate.
            let at = rng.below(s.len() + 1);
            s.truncate(at);
        }
        7 => insert_token(s, syntax, rng),
        8 => {
            // Delete or duplicate a short byte range.
            if s.is_empty() {
                return;
            }
            let a = rng.below(s.len());
            let b = (a + 1 + rng.below(16)).min(s.len());
            if rng.one_in(2) {
                splice(s, a..b, &[]);
            } else {
                let chunk = s[a..b].to_vec();
                splice(s, b..b, &chunk);
            }
        }
        _ => {
            // Replace a word with a word of the grammar.
            let ws = words(s);
            let Some(&(a, b)) = rng.pick(&ws) else { return insert_token(s, syntax, rng) };
            let vocabulary = match syntax {
                Syntax::Yaml => YAML_KEYS,
                Syntax::Urdf => {
                    if rng.one_in(2) {
                        URDF_ELEMENTS
                    } else {
                        URDF_ATTRIBUTES
                    }
                }
                Syntax::Json => JSON_KEYS,
                Syntax::Csv => CSV_ITEMS,
            };
            let w = rng.pick(vocabulary).unwrap_or(&"x");
            splice(s, a..b, w.as_bytes());
        }
    }
}

/// Inserts a token of the grammar at a random place.
fn insert_token(s: &mut Vec<u8>, syntax: Syntax, rng: &mut Rng) {
    let token: &str = match syntax {
        Syntax::Yaml => {
            if rng.one_in(2) {
                rng.pick(YAML_VALUES).unwrap_or(&"x")
            } else {
                rng.pick(&[
                    "key: 1\n", ": ", "- ", "\n", "  ", "# c\n", "---\n", "...\n", "&a ", "*a",
                    ",", "[", "]", "{", "}", "\"", "'", "\t",
                ])
                .unwrap_or(&"x")
            }
        }
        Syntax::Urdf => rng.pick(URDF_SNIPPETS).unwrap_or(&"x"),
        Syntax::Json => rng
            .pick(&["[", "]", "{", "}", ",", ":", "\"", "\"q\": [0]", "0", "\\u0000", "\\ud800"])
            .unwrap_or(&"x"),
        Syntax::Csv => rng.pick(CSV_ITEMS).unwrap_or(&"x"),
    };
    let at = rng.below(s.len() + 1);
    splice(s, at..at, token.as_bytes());
}

/// `key:` occurrences (key range, and the range of its value up to the end of the line or
/// the next `,`/`}` of a flow mapping).
fn yaml_entries(s: &[u8]) -> Vec<((usize, usize), (usize, usize))> {
    let mut out = Vec::new();
    for (a, b) in words(s) {
        if s.get(b) != Some(&b':') {
            continue;
        }
        let mut v = b + 1;
        while s.get(v) == Some(&b' ') {
            v += 1;
        }
        let mut e = v;
        let mut depth = 0i32;
        while e < s.len() && s[e] != b'\n' {
            match s[e] {
                b'[' | b'{' => depth += 1,
                b']' | b'}' if depth == 0 => break,
                b']' | b'}' => depth -= 1,
                b',' if depth == 0 => break,
                _ => {}
            }
            e += 1;
        }
        out.push(((a, b), (v, e)));
    }
    out
}

fn yaml(s: &mut Vec<u8>, rng: &mut Rng) {
    match rng.below(7) {
        6 => {
            // Anchor a value under a fresh name, referring eight times to an anchor already
            // in the text: repeated, the aliases nest (a "billion laughs").
            let entries = yaml_entries(s);
            let Some(&(_, (v, e))) = rng.pick(&entries) else {
                return insert_token(s, Syntax::Yaml, rng);
            };
            let anchors: Vec<Vec<u8>> = words(s)
                .into_iter()
                .filter(|&(a, _)| a > 0 && s[a - 1] == b'&')
                .map(|(a, b)| s[a..b].to_vec())
                .collect();
            let fresh = format!("n{}", rng.below(1000));
            let with = match rng.pick(&anchors) {
                Some(old) => {
                    let old = String::from_utf8_lossy(old);
                    format!("&{fresh} [{}]", vec![format!("*{old}"); 8].join(", "))
                }
                None => format!("&{fresh} [1, 1, 1, 1, 1, 1, 1, 1]"),
            };
            splice(s, v..e, with.as_bytes());
        }
        0 => {
            // Rename a key: another key of the format, a typo, or a different case.
            let entries = yaml_entries(s);
            let Some(&((a, b), _)) = rng.pick(&entries) else {
                return insert_token(s, Syntax::Yaml, rng);
            };
            let with: Vec<u8> = match rng.below(4) {
                0 => s[a..b].to_ascii_uppercase(),
                1 => s[a..b - 1].to_vec(),
                _ => rng.pick(YAML_KEYS).unwrap_or(&"name").as_bytes().to_vec(),
            };
            splice(s, a..b, &with);
        }
        1 | 2 => {
            // Replace a value.
            let entries = yaml_entries(s);
            let Some(&(_, (v, e))) = rng.pick(&entries) else {
                return insert_token(s, Syntax::Yaml, rng);
            };
            let with = rng.pick(YAML_VALUES).unwrap_or(&"0");
            splice(s, v..e, with.as_bytes());
        }
        3 => {
            // Repeat a list item (a link) with its block, past the link limit at times.
            let ls = lines(s);
            let items: Vec<usize> = (0..ls.len())
                .filter(|&i| {
                    let line = &s[ls[i].0..ls[i].1];
                    line.get(indent_of(line)) == Some(&b'-')
                })
                .collect();
            let Some(&i) = rng.pick(&items) else { return insert_token(s, Syntax::Yaml, rng) };
            let ind = indent_of(&s[ls[i].0..ls[i].1]);
            let mut j = i + 1;
            while j < ls.len() {
                let line = &s[ls[j].0..ls[j].1];
                let blank = line.iter().all(|c| c.is_ascii_whitespace());
                if !blank && indent_of(line) <= ind {
                    break;
                }
                j += 1;
            }
            let end = ls[j - 1].1;
            let mut block = s[ls[i].0..end].to_vec();
            if block.last() != Some(&b'\n') {
                block.push(b'\n');
            }
            let times = *rng.pick(&[1, 1, 2, 5, 26, 31, 32]).unwrap_or(&1);
            let copies: Vec<u8> = block.repeat(times);
            splice(s, end..end, &copies);
        }
        4 => {
            // Drop an entry (key and value).
            let entries = yaml_entries(s);
            let Some(&((a, _), (_, e))) = rng.pick(&entries) else { return };
            splice(s, a..e, &[]);
        }
        _ => {
            // Switch a block between flow and block style the crude way: join a line
            // with the next, or break a flow mapping at a comma.
            if rng.one_in(2) {
                let ls = lines(s);
                if let Some(&(_, b)) = rng.pick(&ls)
                    && b > 0
                    && s.get(b - 1) == Some(&b'\n')
                {
                    splice(s, b - 1..b, b" ");
                }
            } else {
                let commas: Vec<usize> = (0..s.len()).filter(|&i| s[i] == b',').collect();
                if let Some(&c) = rng.pick(&commas) {
                    let ind = b"\n      ";
                    splice(s, c + 1..c + 1, ind);
                }
            }
        }
    }
}

/// Elements of an XML text: `(start, end)` byte ranges of whole elements (start tag to end
/// tag, or a self-closing tag), and the range of the name in the start tag.
fn xml_elements(s: &[u8]) -> Vec<((usize, usize), (usize, usize))> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < s.len() {
        if s[i] == b'<' && s.get(i + 1).is_some_and(|c| c.is_ascii_alphabetic()) {
            let name_start = i + 1;
            let mut name_end = name_start;
            while name_end < s.len() && (s[name_end].is_ascii_alphanumeric() || s[name_end] == b'_')
            {
                name_end += 1;
            }
            let Some(close) = s[i..].iter().position(|&c| c == b'>').map(|p| i + p) else { break };
            let name = &s[name_start..name_end];
            let end = if close > 0 && s[close - 1] == b'/' {
                close + 1
            } else {
                // Find the matching end tag, counting nested elements of the same name.
                let mut depth = 1usize;
                let mut k = close + 1;
                let mut end = s.len();
                while k < s.len() {
                    if s[k] == b'<' {
                        let rest = &s[k + 1..];
                        if rest.starts_with(b"/") && rest[1..].starts_with(name) {
                            depth -= 1;
                            if depth == 0 {
                                end = s[k..]
                                    .iter()
                                    .position(|&c| c == b'>')
                                    .map_or(s.len(), |p| k + p + 1);
                                break;
                            }
                        } else if rest.starts_with(name) {
                            let self_closing = s[k..]
                                .iter()
                                .position(|&c| c == b'>')
                                .is_some_and(|p| p > 0 && s[k + p - 1] == b'/');
                            if !self_closing {
                                depth += 1;
                            }
                        }
                    }
                    k += 1;
                }
                end
            };
            out.push(((i, end), (name_start, name_end)));
            i = close + 1;
        } else {
            i += 1;
        }
    }
    out
}

/// Attributes: `(whole, name, value)` ranges of `name="value"` inside tags.
#[allow(clippy::type_complexity)]
fn xml_attributes(s: &[u8]) -> Vec<((usize, usize), (usize, usize), (usize, usize))> {
    let mut out = Vec::new();
    let mut in_tag = false;
    let mut i = 0;
    while i < s.len() {
        match s[i] {
            b'<' => in_tag = true,
            b'>' => in_tag = false,
            c if in_tag
                && (c.is_ascii_alphabetic() || c == b'_')
                && i > 0
                && s[i - 1].is_ascii_whitespace() =>
            {
                let a = i;
                while i < s.len() && (s[i].is_ascii_alphanumeric() || s[i] == b'_' || s[i] == b':')
                {
                    i += 1;
                }
                let name_end = i;
                if s.get(i) == Some(&b'=') && matches!(s.get(i + 1), Some(b'"') | Some(b'\'')) {
                    let quote = s[i + 1];
                    let v = i + 2;
                    if let Some(p) = s[v..].iter().position(|&c| c == quote) {
                        out.push(((a, v + p + 1), (a, name_end), (v, v + p)));
                        i = v + p + 1;
                        continue;
                    }
                }
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    out
}

fn urdf(s: &mut Vec<u8>, rng: &mut Rng) {
    match rng.below(10) {
        9 => {
            // A document type declaration before the root, or an entity reference in a value.
            if rng.one_in(2) {
                let at = find(s, b"<robot").unwrap_or(0);
                let with = rng.pick(URDF_DOCTYPES).unwrap_or(&"<!DOCTYPE robot>");
                splice(s, at..at, with.as_bytes());
            } else {
                let attrs = xml_attributes(s);
                let Some(&(_, _, (a, b))) = rng.pick(&attrs) else { return };
                let with = rng.pick(&["&e;", "&d;", "&a;", "1 &e;", "&#48;"]).unwrap_or(&"&e;");
                splice(s, a..b, with.as_bytes());
            }
        }
        0 => {
            // Drop an element.
            let els = xml_elements(s);
            let Some(&((a, b), _)) = rng.pick(&els) else {
                return insert_token(s, Syntax::Urdf, rng);
            };
            splice(s, a..b, &[]);
        }
        1 => {
            // Duplicate an element (or move a copy elsewhere).
            let els = xml_elements(s);
            let Some(&((a, b), _)) = rng.pick(&els) else {
                return insert_token(s, Syntax::Urdf, rng);
            };
            let copy = s[a..b].to_vec();
            let at = if rng.one_in(2) { b } else { rng.pick(&els).map_or(b, |&((c, _), _)| c) };
            splice(s, at..at, &copy);
        }
        2 => {
            // Rename an element (start and matching end tag).
            let els = xml_elements(s);
            let Some(&((_, b), (na, nb))) = rng.pick(&els) else {
                return insert_token(s, Syntax::Urdf, rng);
            };
            let old = s[na..nb].to_vec();
            let new = rng.pick(URDF_ELEMENTS).unwrap_or(&"link").as_bytes().to_vec();
            let mut end_tag = b"</".to_vec();
            end_tag.extend_from_slice(&old);
            if b > end_tag.len() && s[..b].ends_with(b">") && s[..b - 1].ends_with(&end_tag) {
                let e = b - 1 - old.len();
                splice(s, e..b - 1, &new);
            }
            splice(s, na..nb, &new);
        }
        3 => {
            // Drop an attribute.
            let attrs = xml_attributes(s);
            let Some(&((a, b), _, _)) = rng.pick(&attrs) else { return };
            splice(s, a..b, &[]);
        }
        4 => {
            // Duplicate an attribute (XML forbids it).
            let attrs = xml_attributes(s);
            let Some(&((a, b), _, _)) = rng.pick(&attrs) else { return };
            let mut copy = b" ".to_vec();
            copy.extend_from_slice(&s[a..b]);
            splice(s, b..b, &copy);
        }
        5 => {
            // Rename an attribute.
            let attrs = xml_attributes(s);
            let Some(&(_, (a, b), _)) = rng.pick(&attrs) else { return };
            let with = rng.pick(URDF_ATTRIBUTES).unwrap_or(&"name");
            splice(s, a..b, with.as_bytes());
        }
        6 | 7 => {
            // Give an attribute another value: a malformed vector, a joint type, or the
            // value of another attribute (another link's name: loops, two parents, …).
            let attrs = xml_attributes(s);
            let Some(&(_, _, (a, b))) = rng.pick(&attrs) else { return };
            let with: Vec<u8> = if rng.one_in(3) {
                let &(_, _, (c, d)) = rng.pick(&attrs).unwrap_or(&((0, 0), (0, 0), (0, 0)));
                s[c..d].to_vec()
            } else {
                rng.pick(URDF_VALUES).unwrap_or(&"0").as_bytes().to_vec()
            };
            splice(s, a..b, &with);
        }
        _ => {
            // Add an attribute to a tag.
            let els = xml_elements(s);
            let Some(&(_, (_, nb))) = rng.pick(&els) else {
                return insert_token(s, Syntax::Urdf, rng);
            };
            let name = rng.pick(URDF_ATTRIBUTES).unwrap_or(&"name");
            let value = rng.pick(URDF_VALUES).unwrap_or(&"0");
            let attr = format!(" {name}=\"{value}\"");
            splice(s, nb..nb, attr.as_bytes());
        }
    }
}

/// Balanced `{…}` objects of a JSON text.
fn json_objects(s: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut stack = Vec::new();
    let mut in_string = false;
    let mut i = 0;
    while i < s.len() {
        match s[i] {
            b'\\' if in_string => i += 1,
            b'"' => in_string = !in_string,
            b'{' if !in_string => stack.push(i),
            b'}' if !in_string => {
                if let Some(a) = stack.pop() {
                    out.push((a, i + 1));
                }
            }
            _ => {}
        }
        i += 1;
    }
    out
}

fn json(s: &mut Vec<u8>, rng: &mut Rng) {
    match rng.below(5) {
        0 => {
            // Duplicate or drop a state.
            let objs = json_objects(s);
            let Some(&(a, b)) = rng.pick(&objs) else { return insert_token(s, Syntax::Json, rng) };
            if rng.one_in(3) {
                splice(s, a..b, &[]);
            } else {
                let mut copy = b", ".to_vec();
                copy.extend_from_slice(&s[a..b]);
                let times = *rng.pick(&[1, 1, 3, 50]).unwrap_or(&1);
                let copies = copy.repeat(times);
                splice(s, b..b, &copies);
            }
        }
        1 => {
            // Lengthen or shorten an array of numbers.
            let nums = numbers(s);
            let Some(&(a, b)) = rng.pick(&nums) else { return insert_token(s, Syntax::Json, rng) };
            if rng.one_in(2) {
                let mut copy = s[a..b].to_vec();
                copy.extend_from_slice(b", ");
                splice(s, a..a, &copy);
            } else {
                let end = if s.get(b) == Some(&b',') { b + 1 } else { b };
                splice(s, a..end, &[]);
            }
        }
        2 => {
            // Rename a key.
            let ws = words(s);
            let keys: Vec<(usize, usize)> = ws
                .into_iter()
                .filter(|&(a, b)| a > 0 && s[a - 1] == b'"' && s.get(b) == Some(&b'"'))
                .collect();
            let Some(&(a, b)) = rng.pick(&keys) else { return insert_token(s, Syntax::Json, rng) };
            let with = rng.pick(JSON_KEYS).unwrap_or(&"q");
            splice(s, a..b, with.as_bytes());
        }
        _ => {
            // Replace a value (a number or an array) with another.
            let nums = numbers(s);
            let Some(&(a, b)) = rng.pick(&nums) else { return insert_token(s, Syntax::Json, rng) };
            let (a, b) = if rng.one_in(2) {
                // Widen to the enclosing array.
                let open = s[..a].iter().rposition(|&c| c == b'[');
                let close = s[b..].iter().position(|&c| c == b']').map(|p| b + p + 1);
                match (open, close) {
                    (Some(o), Some(c)) => (o, c),
                    _ => (a, b),
                }
            } else {
                (a, b)
            };
            let with = rng.pick(JSON_VALUES).unwrap_or(&"0");
            splice(s, a..b, with.as_bytes());
        }
    }
}

fn csv(s: &mut Vec<u8>, rng: &mut Rng) {
    let text = String::from_utf8_lossy(s).into_owned();
    let mut items: Vec<String> = text.split(',').map(str::to_string).collect();
    let i = rng.below(items.len());
    match rng.below(5) {
        0 | 1 => items[i] = rng.pick(CSV_ITEMS).unwrap_or(&"0").to_string(),
        2 => {
            let copy = items[i].clone();
            items.insert(i, copy);
        }
        3 => {
            if items.len() > 1 {
                items.remove(i);
            } else {
                items[i].clear();
            }
        }
        _ => {
            let pad = rng.pick(&[" ", "  ", "\t", "\n", "\u{a0}", "\u{2003}"]).unwrap_or(&" ");
            if rng.one_in(2) {
                items[i].insert_str(0, pad);
            } else {
                items[i].push_str(pad);
            }
        }
    }
    *s = items.join(",").into_bytes();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mutations_are_deterministic_and_bounded() {
        let seed = b"name: x\nlinks:\n  - {joint: revolute, a: 1.0}\n";
        for syntax in [Syntax::Yaml, Syntax::Urdf, Syntax::Json, Syntax::Csv] {
            let (mut r1, mut r2) = (Rng::new(7), Rng::new(7));
            for _ in 0..1000 {
                let a = mutate(seed, syntax, &mut r1, 64);
                assert_eq!(a, mutate(seed, syntax, &mut r2, 64));
                assert!(a.len() <= 64);
            }
        }
    }
}
