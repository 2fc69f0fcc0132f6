//! The label notation: plain text with `$…$` formulas in a small subset of LaTeX math.
//!
//! A formula is parsed into [`Node`]s that [`super::layout`] sets. Letters are
//! variables (math italic), digits and operators upright, `\mathbf` bold
//! upright, `\text{…}` and `\mathrm{…}` upright words. Every construct outside
//! the subset is an error that names it and its byte position, so a slide never
//! shows a raw backslash.

use super::error::TextError;
use super::symbols::{Class, command_symbol, greek, italic_letter, math_char};

/// A parsed formula or run of text.
#[derive(Debug, Clone, PartialEq)]
pub enum Node {
    /// One glyph of the math face.
    Symbol {
        /// The character (already mapped to its math alphanumeric code point).
        ch: char,
        /// How it spaces against its neighbours.
        class: Class,
        /// Byte offset in the source, for a missing-glyph error.
        position: usize,
    },
    /// Upright words in the text face (plain text, `\text{…}`).
    Text {
        /// The words.
        text: String,
        /// Byte offset of the first character.
        position: usize,
    },
    /// A base with a subscript, a superscript or both.
    Scripts {
        /// The nucleus.
        base: Box<Node>,
        /// Below right.
        sub: Option<Vec<Node>>,
        /// Above right.
        sup: Option<Vec<Node>>,
    },
    /// `\frac{num}{den}`, set inline (text style).
    Fraction {
        /// Above the bar.
        numerator: Vec<Node>,
        /// Below the bar.
        denominator: Vec<Node>,
    },
    /// `\sqrt{body}`.
    Root(Vec<Node>),
    /// `\vec{body}`: an arrow above.
    VecAccent(Vec<Node>),
    /// `\bar{body}`: a bar above.
    Bar(Vec<Node>),
    /// `{…}`, and each `$…$` formula: one atom of ordinary class.
    Group(Vec<Node>),
    /// A function name set upright with operator spacing (`\sin`).
    Operator {
        /// The name, as `sin`.
        name: String,
        /// Byte offset of its backslash.
        position: usize,
    },
    /// Horizontal space in em (negative for `\!`).
    Space(f32),
}

/// How letters and digits are drawn inside a formula.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Alphabet {
    /// Variables: math italic letters, upright digits.
    Italic,
    /// `\mathbf`: bold upright letters and digits.
    Bold,
    /// `\mathrm`: upright letters.
    Roman,
}

/// Parses a label: plain text with `$…$` formulas. `\$` is a literal dollar sign.
///
/// ```
/// use gimbal::text::{Node, parse};
/// let nodes = parse("point $p'$").unwrap();
/// assert!(matches!(&nodes[0], Node::Text { text, .. } if text == "point "));
/// assert!(matches!(&nodes[1], Node::Group(formula) if matches!(formula[0], Node::Scripts { .. })));
/// let error = parse("$\\iint$").unwrap_err();
/// assert_eq!(error.to_string().split(" (").next().unwrap(), "unsupported `\\iint` at byte 1 of the text");
/// ```
pub fn parse(source: &str) -> Result<Vec<Node>, TextError> {
    let mut nodes = Vec::new();
    let mut text = String::new();
    let mut text_start = 0;
    let mut chars = source.char_indices().peekable();
    while let Some((position, ch)) = chars.next() {
        match ch {
            '\\' => match chars.next() {
                Some((dollar, '$')) => {
                    // A new run from the `$` itself: every run maps byte for byte
                    // onto the source, so a later character's place stays exact.
                    flush_text(&mut nodes, &mut text, text_start);
                    text_start = dollar;
                    text.push('$');
                }
                _ => return Err(unsupported(source, position)),
            },
            '$' => {
                flush_text(&mut nodes, &mut text, text_start);
                let end = closing_dollar(source, position + 1).ok_or_else(|| TextError::Malformed {
                    message: "a `$` that opens a formula is never closed".into(),
                    position,
                })?;
                let mut parser = Parser { source, position: position + 1, end };
                nodes.push(Node::Group(parser.list(Alphabet::Italic, None)?));
                while chars.peek().is_some_and(|&(i, _)| i <= end) {
                    chars.next();
                }
                text_start = end + 1;
            }
            _ => {
                if text.is_empty() {
                    text_start = position;
                }
                text.push(ch);
            }
        }
    }
    flush_text(&mut nodes, &mut text, text_start);
    Ok(nodes)
}

/// The byte of the `$` that closes a formula starting at `from`, skipping escapes such as `\$`.
fn closing_dollar(source: &str, from: usize) -> Option<usize> {
    let mut chars = source[from..].char_indices();
    while let Some((i, ch)) = chars.next() {
        match ch {
            '\\' => {
                chars.next();
            }
            '$' => return Some(from + i),
            _ => {}
        }
    }
    None
}

fn flush_text(nodes: &mut Vec<Node>, text: &mut String, position: usize) {
    if !text.is_empty() {
        nodes.push(Node::Text { text: std::mem::take(text), position });
    }
}

/// The error for the construct starting at `position` (a `\command` or one character).
fn unsupported(source: &str, position: usize) -> TextError {
    let rest = &source[position..];
    let construct = match rest.strip_prefix('\\') {
        Some(after) => {
            let name: String = after.chars().take_while(char::is_ascii_alphabetic).collect();
            match (name.is_empty(), after.chars().next()) {
                (false, _) => format!("\\{name}"),
                (true, Some(c)) => format!("\\{c}"),
                (true, None) => "\\".to_string(),
            }
        }
        None => rest.chars().next().map(String::from).unwrap_or_default(),
    };
    TextError::Unsupported { construct, position }
}

/// A recursive-descent parser over one formula, `source[position..end]`.
struct Parser<'a> {
    source: &'a str,
    position: usize,
    end: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<char> {
        self.source[self.position..self.end].chars().next()
    }

    fn bump(&mut self) -> Option<(usize, char)> {
        let ch = self.peek()?;
        let at = self.position;
        self.position += ch.len_utf8();
        Some((at, ch))
    }

    fn skip_spaces(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.bump();
        }
    }

    fn malformed(&self, message: &str, position: usize) -> TextError {
        TextError::Malformed { message: message.to_string(), position }
    }

    /// Atoms up to the end of the formula, or up to the `}` that closes the group opened at `open`.
    fn list(&mut self, alphabet: Alphabet, open: Option<usize>) -> Result<Vec<Node>, TextError> {
        let mut nodes = Vec::new();
        loop {
            self.skip_spaces();
            match self.peek() {
                None => {
                    return match open {
                        Some(at) => Err(self.malformed("a `{` is never closed", at)),
                        None => Ok(nodes),
                    };
                }
                Some('}') => {
                    let (at, _) = self.bump().unwrap_or((self.position, '}'));
                    return match open {
                        Some(_) => Ok(nodes),
                        None => Err(self.malformed("a `}` closes nothing", at)),
                    };
                }
                Some('^' | '_' | '\'') => {
                    let base = nodes.pop().unwrap_or(Node::Group(Vec::new()));
                    nodes.push(self.scripts(base, alphabet)?);
                }
                Some(_) => nodes.extend(self.atom(alphabet)?),
            }
        }
    }

    /// Subscripts, superscripts and primes after `base`.
    fn scripts(&mut self, base: Node, alphabet: Alphabet) -> Result<Node, TextError> {
        let (mut sub, mut sup): (Option<Vec<Node>>, Option<Vec<Node>>) = (None, None);
        loop {
            self.skip_spaces();
            match self.peek() {
                Some('\'') => {
                    let (at, _) = self.bump().unwrap_or((self.position, '\''));
                    let prime = Node::Symbol { ch: '\u{2032}', class: Class::Ord, position: at };
                    sup.get_or_insert_with(Vec::new).insert(0, prime);
                }
                Some(mark @ ('^' | '_')) => {
                    let (at, _) = self.bump().unwrap_or((self.position, mark));
                    let slot = if mark == '^' { &mut sup } else { &mut sub };
                    let primes_only = slot.as_ref().is_some_and(|s| s.iter().all(is_prime));
                    if slot.is_some() && !(mark == '^' && primes_only) {
                        let which = if mark == '^' { "superscript" } else { "subscript" };
                        return Err(self.malformed(&format!("a second {which} on one base"), at));
                    }
                    let script = self.argument(alphabet, at, mark)?;
                    slot.get_or_insert_with(Vec::new).extend(script);
                }
                _ => break,
            }
        }
        Ok(Node::Scripts { base: Box::new(base), sub, sup })
    }

    /// The argument of `^`, `_` or a command: a `{group}` or a single atom.
    fn argument(&mut self, alphabet: Alphabet, owner: usize, what: char) -> Result<Vec<Node>, TextError> {
        self.skip_spaces();
        match self.peek() {
            None | Some('}') => Err(self.malformed(&format!("`{what}` needs an argument"), owner)),
            Some('{') => {
                let (at, _) = self.bump().unwrap_or((self.position, '{'));
                self.list(alphabet, Some(at))
            }
            Some('^' | '_' | '\'') => Err(self.malformed(&format!("`{what}` needs an argument"), owner)),
            Some(_) => self.atom(alphabet),
        }
    }

    /// A `{group}` argument of a command, which must be braced.
    fn braced(&mut self, alphabet: Alphabet, command: &str, at: usize) -> Result<Vec<Node>, TextError> {
        self.skip_spaces();
        if self.peek() != Some('{') {
            return Err(self.malformed(&format!("`\\{command}` needs a {{…}} argument"), at));
        }
        let (open, _) = self.bump().unwrap_or((self.position, '{'));
        self.list(alphabet, Some(open))
    }

    /// One atom: a character, a `{group}` or a command (which may expand to nothing, as a space does).
    fn atom(&mut self, alphabet: Alphabet) -> Result<Vec<Node>, TextError> {
        let Some((at, ch)) = self.bump() else { return Ok(Vec::new()) };
        match ch {
            '{' => Ok(vec![Node::Group(self.list(alphabet, Some(at))?)]),
            '\\' => self.command(alphabet, at),
            '~' => Ok(vec![Node::Space(1.0 / 3.0)]),
            _ => Ok(vec![self.character(ch, alphabet, at)?]),
        }
    }

    /// A plain character of a formula in the current alphabet.
    fn character(&self, ch: char, alphabet: Alphabet, at: usize) -> Result<Node, TextError> {
        if ch.is_ascii_alphabetic() || ch.is_ascii_digit() {
            let mapped = match alphabet {
                Alphabet::Italic => italic_letter(ch),
                Alphabet::Bold => super::symbols::bold(ch),
                Alphabet::Roman => ch,
            };
            return Ok(Node::Symbol { ch: mapped, class: Class::Ord, position: at });
        }
        match math_char(ch) {
            Some((mapped, class)) => Ok(Node::Symbol { ch: mapped, class, position: at }),
            None => Err(unsupported(self.source, at)),
        }
    }

    /// A `\command` whose backslash is at `at`.
    fn command(&mut self, alphabet: Alphabet, at: usize) -> Result<Vec<Node>, TextError> {
        let rest = &self.source[self.position..self.end];
        let name: String = rest.chars().take_while(char::is_ascii_alphabetic).collect();
        if name.is_empty() {
            let Some((_, ch)) = self.bump() else { return Err(unsupported(self.source, at)) };
            return match ch {
                ',' => Ok(vec![Node::Space(3.0 / 18.0)]),
                ':' | '>' => Ok(vec![Node::Space(4.0 / 18.0)]),
                ';' => Ok(vec![Node::Space(5.0 / 18.0)]),
                '!' => Ok(vec![Node::Space(-3.0 / 18.0)]),
                ' ' => Ok(vec![Node::Space(1.0 / 3.0)]),
                '{' => Ok(vec![Node::Symbol { ch: '{', class: Class::Open, position: at }]),
                '}' => Ok(vec![Node::Symbol { ch: '}', class: Class::Close, position: at }]),
                '|' => Ok(vec![Node::Symbol { ch: '\u{2016}', class: Class::Ord, position: at }]),
                '$' | '%' | '#' | '&' | '_' => Ok(vec![Node::Symbol { ch, class: Class::Ord, position: at }]),
                _ => Err(unsupported(self.source, at)),
            };
        }
        self.position += name.len();
        match name.as_str() {
            "frac" | "tfrac" | "dfrac" => {
                let numerator = self.braced(alphabet, &name, at)?;
                let denominator = self.braced(alphabet, &name, at)?;
                Ok(vec![Node::Fraction { numerator, denominator }])
            }
            "sqrt" => Ok(vec![Node::Root(self.braced(alphabet, &name, at)?)]),
            "vec" => Ok(vec![Node::VecAccent(self.argument(alphabet, at, 'v')?)]),
            "bar" | "overline" => Ok(vec![Node::Bar(self.argument(alphabet, at, 'b')?)]),
            "mathbf" | "boldsymbol" | "bm" => {
                Ok(vec![Node::Group(self.braced(Alphabet::Bold, &name, at)?)])
            }
            "mathrm" | "operatorname" => Ok(vec![Node::Group(self.braced(Alphabet::Roman, &name, at)?)]),
            "mathit" => Ok(vec![Node::Group(self.braced(Alphabet::Italic, &name, at)?)]),
            "text" | "textrm" | "mbox" => self.text_argument(&name, at),
            "quad" => Ok(vec![Node::Space(1.0)]),
            "qquad" => Ok(vec![Node::Space(2.0)]),
            "left" | "right" | "big" | "Big" => Ok(Vec::new()),
            _ => {
                if let Some(ch) = greek(&name) {
                    return Ok(vec![Node::Symbol { ch, class: Class::Ord, position: at }]);
                }
                if let Some((ch, class)) = command_symbol(&name) {
                    return Ok(vec![Node::Symbol { ch, class, position: at }]);
                }
                if super::symbols::is_function_name(&name) {
                    return Ok(vec![Node::Operator { name, position: at }]);
                }
                Err(unsupported(self.source, at))
            }
        }
    }

    /// `\text{words}`: the braces' content verbatim (no nested braces), in the text face.
    fn text_argument(&mut self, name: &str, at: usize) -> Result<Vec<Node>, TextError> {
        self.skip_spaces();
        if self.peek() != Some('{') {
            return Err(self.malformed(&format!("`\\{name}` needs a {{…}} argument"), at));
        }
        let (open, _) = self.bump().unwrap_or((self.position, '{'));
        let start = self.position;
        let rest = &self.source[start..self.end];
        let close = rest.find('}').ok_or_else(|| self.malformed("a `{` is never closed", open))?;
        let words = &rest[..close];
        if let Some(i) = words.find(['{', '\\']) {
            return Err(unsupported(self.source, start + i));
        }
        self.position = start + close + 1;
        Ok(vec![Node::Text { text: words.to_string(), position: start }])
    }
}

fn is_prime(node: &Node) -> bool {
    matches!(node, Node::Symbol { ch: '\u{2032}', .. })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error_at(source: &str) -> (String, usize) {
        match parse(source).unwrap_err() {
            TextError::Unsupported { construct, position } => (construct, position),
            TextError::Malformed { message, position } => (message, position),
            other => panic!("{other}"),
        }
    }

    #[test]
    fn plain_text_is_one_run_and_an_escaped_dollar_starts_the_next() {
        assert_eq!(parse("Step 3").unwrap(), vec![Node::Text { text: "Step 3".into(), position: 0 }]);
        let nodes = parse("cost \\$5 $\\$$").unwrap();
        assert_eq!(nodes[0], Node::Text { text: "cost ".into(), position: 0 });
        assert_eq!(nodes[1], Node::Text { text: "$5 ".into(), position: 6 }); // the `$` is byte 6
        // A character after an escape is placed at its own byte: φ is bytes 2..4, 😀 byte 4.
        let error = crate::text::set("\\$φ😀", 12.0).unwrap_err();
        assert!(matches!(error, TextError::MissingGlyph { position: 4, .. }), "{error}");
    }

    /// The nodes of the one formula `source` holds.
    fn formula(source: &str) -> Vec<Node> {
        match parse(source).unwrap().as_slice() {
            [Node::Group(nodes)] => nodes.clone(),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn letters_are_italic_and_digits_upright() {
        let nodes = formula("$x2$");
        assert_eq!(nodes[0], Node::Symbol { ch: '\u{1D465}', class: Class::Ord, position: 1 });
        assert_eq!(nodes[1], Node::Symbol { ch: '2', class: Class::Ord, position: 2 });
    }

    #[test]
    fn a_prime_is_a_superscript() {
        let Node::Scripts { sup: Some(sup), sub: None, .. } = &formula("$p''$")[0] else { panic!() };
        assert_eq!(sup.len(), 2);
        assert!(sup.iter().all(is_prime));
        // A prime and a superscript share the slot: p'^2.
        let Node::Scripts { sup: Some(sup), .. } = &formula("$p'^2$")[0] else { panic!() };
        assert_eq!(sup.len(), 2);
    }

    #[test]
    fn errors_name_the_construct_and_its_byte() {
        assert_eq!(error_at("ab $x \\iint$"), ("\\iint".into(), 6));
        assert_eq!(error_at("$a & b$"), ("&".into(), 3));
        assert_eq!(error_at("\\alpha outside"), ("\\alpha".into(), 0));
        assert_eq!(error_at("$x$ then $y"), ("a `$` that opens a formula is never closed".into(), 9));
        assert_eq!(error_at("$x^$").1, 2);
        assert_eq!(error_at("$x_1_2$"), ("a second subscript on one base".into(), 4));
        assert_eq!(error_at("${a$").1, 1);
        assert_eq!(error_at("$a}$").1, 2);
        assert_eq!(error_at("$\\frac{1}2$").1, 1);
        assert_eq!(error_at("$\\\\$"), ("\\\\".into(), 1));
    }
}
