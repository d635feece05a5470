//! Events → a spanned tree; anchors and aliases resolved, duplicate keys rejected.

use std::collections::HashMap;

use yaml_rust2::parser::{Event, MarkedEventReceiver, Parser};
use yaml_rust2::scanner::{Marker, TScalarStyle};

use crate::error::Span;

/// One YAML node and where it starts.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Node {
    pub kind: NodeKind,
    pub span: Span,
}

/// The three kinds of YAML node. Scalars keep their text: typing is the decoder's job.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum NodeKind {
    /// `quoted` is true for single- or double-quoted scalars and block literals.
    Scalar {
        text: String,
        quoted: bool,
    },
    Seq(Vec<Node>),
    Map(Vec<(Node, Node)>),
}

/// A problem found while reading the document: the message and its position.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SyntaxError {
    pub span: Span,
    /// The YAML path where the problem is, when known (e.g. a duplicate key's).
    pub path: String,
    pub message: String,
}

/// Parses one YAML document. An empty document is `None`.
pub(crate) fn parse(text: &str) -> Result<Option<Node>, SyntaxError> {
    let mut builder = Builder::default();
    let mut parser = Parser::new_from_str(text);
    parser.load(&mut builder, true).map_err(|e| SyntaxError {
        span: span(*e.marker()),
        path: String::new(),
        message: e.info().to_string(),
    })?;
    if let Some(err) = builder.error {
        return Err(err);
    }
    Ok(builder.root)
}

fn span(mark: Marker) -> Span {
    // yaml-rust2 reports lines from 1 and columns from 0.
    Span { line: mark.line(), col: mark.col() + 1 }
}

enum Open {
    Seq {
        items: Vec<Node>,
        span: Span,
        anchor: usize,
        path: String,
    },
    Map {
        entries: Vec<(Node, Node)>,
        pending: Option<Node>,
        span: Span,
        anchor: usize,
        path: String,
    },
}

#[derive(Default)]
struct Builder {
    stack: Vec<Open>,
    /// Each anchor's node and its size in nodes.
    anchors: HashMap<usize, (Node, usize)>,
    /// Nodes created by copying aliases so far (bounded: an alias bomb is an error).
    expanded: usize,
    root: Option<Node>,
    documents: usize,
    error: Option<SyntaxError>,
}

impl Builder {
    fn fail(&mut self, span: Span, message: String) {
        self.fail_at(span, String::new(), message);
    }

    fn fail_at(&mut self, span: Span, path: String, message: String) {
        if self.error.is_none() {
            self.error = Some(SyntaxError { span, path, message });
        }
    }

    /// The YAML path of the node about to be finished or opened.
    fn next_path(&self) -> String {
        match self.stack.last() {
            None => String::new(),
            Some(Open::Seq { items, path, .. }) => format!("{path}[{}]", items.len()),
            Some(Open::Map { pending, path, .. }) => match pending {
                Some(Node { kind: NodeKind::Scalar { text, .. }, .. }) if path.is_empty() => {
                    text.clone()
                }
                Some(Node { kind: NodeKind::Scalar { text, .. }, .. }) => format!("{path}.{text}"),
                _ => path.clone(),
            },
        }
    }

    fn finish(&mut self, node: Node, anchor: usize) {
        if anchor > 0 {
            let size = size(&node);
            self.anchors.insert(anchor, (node.clone(), size));
        }
        match self.stack.last_mut() {
            None => {
                if self.root.is_none() {
                    self.root = Some(node);
                }
            }
            Some(Open::Seq { items, .. }) => items.push(node),
            Some(Open::Map { entries, pending, path, .. }) => match pending.take() {
                None => *pending = Some(node),
                Some(key) => {
                    let duplicate = match &key.kind {
                        NodeKind::Scalar { text, .. } => entries.iter().find_map(|(k, _)| {
                            matches!(&k.kind, NodeKind::Scalar { text: t, .. } if t == text)
                                .then_some((text.clone(), k.span))
                        }),
                        _ => None,
                    };
                    match duplicate {
                        Some((text, first)) => {
                            let at = key.span;
                            let path = if path.is_empty() {
                                text.clone()
                            } else {
                                format!("{path}.{text}")
                            };
                            let message = format!(
                                "duplicate key `{text}` (first given at line {})",
                                first.line
                            );
                            self.fail_at(at, path, message);
                        }
                        None => entries.push((key, node)),
                    }
                }
            },
        }
    }
}

/// How many nodes aliases may copy in all: each alias copies its anchor's tree, so nested
/// aliases grow exponentially ("billion laughs"); no model comes near this.
const MAX_EXPANDED: usize = 100_000;

/// The number of nodes in a tree.
fn size(node: &Node) -> usize {
    1 + match &node.kind {
        NodeKind::Seq(items) => items.iter().map(size).sum(),
        NodeKind::Map(entries) => entries.iter().map(|(k, v)| size(k) + size(v)).sum(),
        _ => 0,
    }
}

impl MarkedEventReceiver for Builder {
    fn on_event(&mut self, ev: Event, mark: Marker) {
        if self.error.is_some() {
            return;
        }
        let at = span(mark);
        match ev {
            Event::Scalar(text, style, anchor, _tag) => {
                let quoted = !matches!(style, TScalarStyle::Plain);
                let node = Node { kind: NodeKind::Scalar { text, quoted }, span: at };
                self.finish(node, anchor);
            }
            Event::SequenceStart(anchor, _) => {
                let path = self.next_path();
                self.stack.push(Open::Seq { items: Vec::new(), span: at, anchor, path });
            }
            Event::MappingStart(anchor, _) => {
                let path = self.next_path();
                let entries = Vec::new();
                self.stack.push(Open::Map { entries, pending: None, span: at, anchor, path });
            }
            Event::SequenceEnd | Event::MappingEnd => match self.stack.pop() {
                Some(Open::Seq { items, span, anchor, .. }) => {
                    self.finish(Node { kind: NodeKind::Seq(items), span }, anchor);
                }
                Some(Open::Map { entries, span, anchor, .. }) => {
                    // A block mapping's start event sits at the colon after its first key:
                    // the mapping starts where that key does.
                    let span = match entries.first() {
                        Some((k, _)) if (k.span.line, k.span.col) < (span.line, span.col) => k.span,
                        _ => span,
                    };
                    self.finish(Node { kind: NodeKind::Map(entries), span }, anchor);
                }
                None => self.fail(at, "unbalanced end of collection".to_string()),
            },
            Event::Alias(id) => match self.anchors.get(&id) {
                Some((_, n)) if self.expanded + n > MAX_EXPANDED => {
                    let message = format!(
                        "aliases that expand to more than {MAX_EXPANDED} nodes (a model needs a few hundred)"
                    );
                    self.fail(at, message);
                }
                Some((node, n)) => {
                    self.expanded += n;
                    let node = Node { kind: node.kind.clone(), span: at };
                    self.finish(node, 0);
                }
                None => self.fail(at, "alias to an unknown anchor".to_string()),
            },
            Event::DocumentStart => {
                self.documents += 1;
                if self.documents > 1 {
                    self.fail(at, "a second document (a model file holds one)".to_string());
                }
            }
            Event::Nothing | Event::StreamStart | Event::StreamEnd | Event::DocumentEnd => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_are_one_based() {
        let root = parse("a: 1\nb:\n  - x\n").unwrap().unwrap();
        let NodeKind::Map(entries) = root.kind else { panic!("map expected") };
        assert_eq!(entries[0].1.span, Span { line: 1, col: 4 });
        let NodeKind::Seq(items) = &entries[1].1.kind else { panic!("seq expected") };
        assert_eq!(items[0].span, Span { line: 3, col: 5 });
    }

    #[test]
    fn duplicate_keys_are_rejected() {
        let err = parse("a: 1\na: 2\n").unwrap_err();
        assert_eq!(err.span.line, 2);
        assert_eq!(err.path, "a");
        assert!(err.message.contains("duplicate key `a`"), "{}", err.message);
        let err = parse("l:\n  - {x: 1, x: 2}\n").unwrap_err();
        assert_eq!(err.path, "l[0].x");
    }

    #[test]
    fn aliases_resolve() {
        let root = parse("a: &x [1, 2]\nb: *x\n").unwrap().unwrap();
        let NodeKind::Map(entries) = root.kind else { panic!("map expected") };
        assert_eq!(
            std::mem::discriminant(&entries[1].1.kind),
            std::mem::discriminant(&entries[0].1.kind)
        );
    }

    #[test]
    fn syntax_errors_have_positions() {
        let err = parse("a: [1, 2\nb: 3\n").unwrap_err();
        assert!(err.span.line >= 1);
    }

    #[test]
    fn a_second_document_is_rejected() {
        let err = parse("a: 1\n---\nb: 2\n").unwrap_err();
        assert!(err.message.contains("second document"), "{}", err.message);
    }

    #[test]
    fn block_mappings_start_at_their_first_key() {
        let root = parse("\nname: x\nconvention: y\n").unwrap().unwrap();
        assert_eq!(root.span, Span { line: 2, col: 1 });
    }

    #[test]
    fn empty_document_is_none() {
        assert_eq!(parse("").unwrap(), None);
        assert_eq!(parse("# only a comment\n").unwrap(), None);
    }
}
