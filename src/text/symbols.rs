//! The characters of the notation: letters to math alphanumerics, Greek and
//! operator commands to code points, each with its TeX spacing class.
//!
//! Code points are Unicode's Mathematical Alphanumeric Symbols (U+1D400 on),
//! which the math face draws in its italic and bold styles.

/// TeX's atom classes, which decide the space between neighbours (The TeXbook, ch. 18).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    /// Variables, digits, `\infty`.
    Ord,
    /// Large operators and function names (`\sum`, `\sin`).
    Op,
    /// Binary operators: `+ − × ·`.
    Bin,
    /// Relations: `= < → ≤`.
    Rel,
    /// Opening delimiters.
    Open,
    /// Closing delimiters.
    Close,
    /// Punctuation: `,` `;`.
    Punct,
}

/// A Latin letter as a math italic variable (`h` is Planck's U+210E); anything else unchanged.
///
/// ```
/// assert_eq!(gimbal::text::symbols::italic_letter('a'), '\u{1D44E}');
/// assert_eq!(gimbal::text::symbols::italic_letter('7'), '7');
/// ```
pub fn italic_letter(ch: char) -> char {
    match ch {
        'h' => '\u{210E}',
        'A'..='Z' => offset('\u{1D434}', ch as u32 - 'A' as u32),
        'a'..='z' => offset('\u{1D44E}', ch as u32 - 'a' as u32),
        _ => ch,
    }
}

/// A Latin letter or digit in bold upright (`\mathbf`); anything else unchanged.
pub fn bold(ch: char) -> char {
    match ch {
        'A'..='Z' => offset('\u{1D400}', ch as u32 - 'A' as u32),
        'a'..='z' => offset('\u{1D41A}', ch as u32 - 'a' as u32),
        '0'..='9' => offset('\u{1D7CE}', ch as u32 - '0' as u32),
        _ => ch,
    }
}

fn offset(start: char, by: u32) -> char {
    char::from_u32(start as u32 + by).unwrap_or(start)
}

/// The Greek letter a command names: lower case italic, upper case upright, as TeX sets them.
///
/// ```
/// assert_eq!(gimbal::text::symbols::greek("phi"), Some('\u{1D719}'));
/// assert_eq!(gimbal::text::symbols::greek("Omega"), Some('Ω'));
/// assert_eq!(gimbal::text::symbols::greek("phy"), None);
/// ```
pub fn greek(name: &str) -> Option<char> {
    // Italic small Greek: U+1D6FC is α, then Unicode's order of U+03B1..U+03C9.
    let small = |base: char| offset('\u{1D6FC}', base as u32 - 'α' as u32);
    let ch = match name {
        "alpha" => small('α'),
        "beta" => small('β'),
        "gamma" => small('γ'),
        "delta" => small('δ'),
        "epsilon" => '\u{1D716}',
        "varepsilon" => small('ε'),
        "zeta" => small('ζ'),
        "eta" => small('η'),
        "theta" => small('θ'),
        "vartheta" => '\u{1D717}',
        "iota" => small('ι'),
        "kappa" => small('κ'),
        "lambda" => small('λ'),
        "mu" => small('μ'),
        "nu" => small('ν'),
        "xi" => small('ξ'),
        "omicron" => small('ο'),
        "pi" => small('π'),
        "varpi" => '\u{1D71B}',
        "rho" => small('ρ'),
        "varrho" => '\u{1D71A}',
        "sigma" => small('σ'),
        "varsigma" => small('ς'),
        "tau" => small('τ'),
        "upsilon" => small('υ'),
        "phi" => '\u{1D719}',
        "varphi" => small('φ'),
        "chi" => small('χ'),
        "psi" => small('ψ'),
        "omega" => small('ω'),
        "Gamma" => 'Γ',
        "Delta" => 'Δ',
        "Theta" => 'Θ',
        "Lambda" => 'Λ',
        "Xi" => 'Ξ',
        "Pi" => 'Π',
        "Sigma" => 'Σ',
        "Upsilon" => 'Υ',
        "Phi" => 'Φ',
        "Psi" => 'Ψ',
        "Omega" => 'Ω',
        _ => return None,
    };
    Some(ch)
}

/// Every Greek command [`greek`] knows, for tests and docs.
pub const GREEK_COMMANDS: [&str; 41] = [
    "alpha",
    "beta",
    "gamma",
    "delta",
    "epsilon",
    "varepsilon",
    "zeta",
    "eta",
    "theta",
    "vartheta",
    "iota",
    "kappa",
    "lambda",
    "mu",
    "nu",
    "xi",
    "omicron",
    "pi",
    "varpi",
    "rho",
    "varrho",
    "sigma",
    "varsigma",
    "tau",
    "upsilon",
    "phi",
    "varphi",
    "chi",
    "psi",
    "omega",
    "Gamma",
    "Delta",
    "Theta",
    "Lambda",
    "Xi",
    "Pi",
    "Sigma",
    "Upsilon",
    "Phi",
    "Psi",
    "Omega",
];

/// A plain character inside a formula (not a letter or digit): its glyph and class.
pub fn math_char(ch: char) -> Option<(char, Class)> {
    let entry = match ch {
        '+' => ('+', Class::Bin),
        '-' => ('\u{2212}', Class::Bin),
        '*' => ('\u{2217}', Class::Bin),
        '=' | '<' | '>' | ':' => (ch, Class::Rel),
        ',' | ';' => (ch, Class::Punct),
        '(' | '[' => (ch, Class::Open),
        ')' | ']' | '!' | '?' => (ch, Class::Close),
        '.' | '/' | '|' => (ch, Class::Ord),
        // Greek pasted as Unicode: small letters italic, as their commands.
        'α'..='ω' => (offset('\u{1D6FC}', ch as u32 - 'α' as u32), Class::Ord),
        'Α'..='Ω' => (ch, Class::Ord),
        '×' | '·' | '±' | '∓' | '∘' => (ch, Class::Bin),
        '→' | '←' | '≤' | '≥' | '≠' | '≈' | '∈' | '⊥' => (ch, Class::Rel),
        '∞' | '∂' | '∇' | '′' => (ch, Class::Ord),
        _ => return None,
    };
    Some(entry)
}

/// A symbol command: `\times`, `\to`, `\infty`, ...
pub fn command_symbol(name: &str) -> Option<(char, Class)> {
    let entry = match name {
        "times" => ('×', Class::Bin),
        "cdot" => ('\u{22C5}', Class::Bin),
        "pm" => ('±', Class::Bin),
        "mp" => ('∓', Class::Bin),
        "circ" => ('∘', Class::Bin),
        "ast" => ('\u{2217}', Class::Bin),
        "div" => ('÷', Class::Bin),
        "cross" => ('×', Class::Bin),
        "to" | "rightarrow" => ('→', Class::Rel),
        "leftarrow" | "gets" => ('←', Class::Rel),
        "mapsto" => ('↦', Class::Rel),
        "Rightarrow" | "implies" => ('⇒', Class::Rel),
        "leftrightarrow" => ('↔', Class::Rel),
        "le" | "leq" => ('≤', Class::Rel),
        "ge" | "geq" => ('≥', Class::Rel),
        "ne" | "neq" => ('≠', Class::Rel),
        "approx" => ('≈', Class::Rel),
        "equiv" => ('≡', Class::Rel),
        "sim" => ('∼', Class::Rel),
        "propto" => ('∝', Class::Rel),
        "in" => ('∈', Class::Rel),
        "perp" => ('⊥', Class::Rel),
        "parallel" => ('∥', Class::Rel),
        "infty" => ('∞', Class::Ord),
        "partial" => ('\u{1D715}', Class::Ord),
        "nabla" => ('∇', Class::Ord),
        "prime" => ('′', Class::Ord),
        "ldots" | "dots" => ('…', Class::Ord),
        "cdots" => ('⋯', Class::Ord),
        "langle" => ('⟨', Class::Open),
        "rangle" => ('⟩', Class::Close),
        "lbrace" => ('{', Class::Open),
        "rbrace" => ('}', Class::Close),
        "sum" => ('∑', Class::Op),
        "degree" => ('°', Class::Ord),
        _ => return None,
    };
    Some(entry)
}

/// Every symbol command [`command_symbol`] knows, for tests and docs.
pub const SYMBOL_COMMANDS: [&str; 39] = [
    "times",
    "cdot",
    "pm",
    "mp",
    "circ",
    "ast",
    "div",
    "cross",
    "to",
    "rightarrow",
    "leftarrow",
    "gets",
    "mapsto",
    "Rightarrow",
    "implies",
    "leftrightarrow",
    "le",
    "leq",
    "ge",
    "geq",
    "ne",
    "neq",
    "approx",
    "equiv",
    "sim",
    "propto",
    "in",
    "perp",
    "parallel",
    "infty",
    "partial",
    "nabla",
    "prime",
    "ldots",
    "dots",
    "cdots",
    "langle",
    "rangle",
    "sum",
];

/// Function names set upright with operator spacing: `\sin θ`.
pub const FUNCTION_NAMES: [&str; 16] = [
    "sin", "cos", "tan", "cot", "sec", "csc", "arcsin", "arccos", "arctan", "exp", "log", "ln", "det", "min",
    "max", "atan",
];

/// Whether `\name` is a function name ([`FUNCTION_NAMES`]).
pub fn is_function_name(name: &str) -> bool {
    FUNCTION_NAMES.contains(&name)
}
