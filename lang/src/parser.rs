//! The chumsky parser from tokens to the `ast`, with panic-mode recovery: a statement that does
//! not parse is reported and skipped (brackets kept balanced) up to its `;`, its block, or the
//! next statement keyword, so one mistake does not hide the next. It knows the grammar only:
//! names are not resolved here.

// Whether a chumsky combinator is `Copy` depends on what it wraps; cloning them all keeps the
// grammar readable and stable when one of them changes.
#![allow(clippy::clone_on_copy)]

use chumsky::input::ValueInput;
use chumsky::prelude::*;

use crate::ast::{
    ActionDecl, Attr, AttrValue, BinOp, CmpOp, Cond, DeriveDecl, DoBody, Domain, Expr, ExprKind,
    File, Ident, Item, Lit, ObjectDecl, ParamDecl, Path, PredDecl, Problem, TypeDecl,
};
use crate::span::{FileId, Span};
use crate::token::{Keyword, Token};

pub(crate) type ParseError<'tok, 'src> = Rich<'tok, Token<'src>, SimpleSpan>;
type Extra<'tok, 'src> = extra::Err<ParseError<'tok, 'src>>;

/// What the parser returns besides the tree: spans it skipped while recovering.
pub(crate) struct Parsed<'tok, 'src> {
    pub file: File,
    pub skipped: Vec<SimpleSpan>,
    pub errors: Vec<ParseError<'tok, 'src>>,
}

/// Parse a token stream of `file`; `eoi` is the byte length of the text.
pub(crate) fn parse<'tok, 'src: 'tok>(
    file: FileId,
    tokens: &'tok [(Token<'src>, SimpleSpan)],
    eoi: usize,
) -> Parsed<'tok, 'src> {
    let input = tokens.map(SimpleSpan::from(eoi..eoi), |(t, s)| (t, s));
    let (output, errors) = file_parser(file).parse(input).into_output_errors();
    let mut items = Vec::new();
    let mut skipped = Vec::new();
    for node in output.unwrap_or_default() {
        match node {
            Node::Item(item) => items.push(item),
            Node::Skipped(span) => skipped.push(span),
        }
    }
    Parsed {
        file: File { items },
        skipped,
        errors,
    }
}

/// A parsed piece or a stretch skipped by recovery.
#[derive(Clone, Debug)]
enum Node<T> {
    Item(T),
    Skipped(SimpleSpan),
}

enum Decl {
    Types(Vec<TypeDecl>),
    Pred(PredDecl),
    Action(ActionDecl),
    Derive(DeriveDecl),
}

/// How many operands one chain of `+`, `and`, … (or prefixes, or postfixes) may have: the
/// tree stays shallow, so checking and evaluating it never nears the stack's end.
const MAX_CHAIN: usize = 64;

/// A postfix of an operand: `.name` or `[n]`.
enum Postfix {
    Field(Ident),
    Index(f64, Span),
}

/// `l op r`, spanning both.
fn bin(l: Expr, (op, r): (BinOp, Expr)) -> Expr {
    Expr {
        span: l.span.to(r.span),
        kind: ExprKind::Binary(op, Box::new(l), Box::new(r)),
    }
}

/// A condition as the checker sees it: an atom (`p(a)`, `!p(a)`), a comparison of two
/// parameters (`a != b`), or any other expression.
#[allow(clippy::wildcard_enum_match_arm)] // every other form is an expression
fn to_cond(e: Expr) -> Cond {
    fn names(args: &[Expr]) -> Option<Vec<Ident>> {
        args.iter()
            .map(|a| match &a.kind {
                ExprKind::Name(i) => Some(i.clone()),
                _ => None,
            })
            .collect()
    }
    let span = e.span;
    match &e.kind {
        ExprKind::Call(pred, args) => {
            if let Some(args) = names(args) {
                return Cond::Lit(Lit {
                    positive: true,
                    pred: pred.clone(),
                    args,
                    span,
                });
            }
        }
        ExprKind::Not(inner) => {
            if let ExprKind::Call(pred, args) = &inner.kind
                && let Some(args) = names(args)
            {
                return Cond::Lit(Lit {
                    positive: false,
                    pred: pred.clone(),
                    args,
                    span,
                });
            }
        }
        ExprKind::Compare(op @ (CmpOp::Eq | CmpOp::Ne), a, b, None) => {
            if let (ExprKind::Name(a), ExprKind::Name(b)) = (&a.kind, &b.kind) {
                return Cond::Cmp {
                    a: a.clone(),
                    b: b.clone(),
                    equal: *op == CmpOp::Eq,
                    span,
                };
            }
        }
        _ => {}
    }
    Cond::Expr(e)
}

enum Clause {
    Uses(Vec<Ident>),
    Pre(Vec<Cond>),
    Eff(Vec<Lit>),
    Do(DoBody),
}

enum Section {
    Objects(Vec<Node<ObjectDecl>>),
    Init(Vec<Node<Vec<Lit>>>),
    Goal(Vec<Node<Vec<Lit>>>),
}

fn kw<'tok, 'src: 'tok, I>(
    keyword: Keyword,
) -> impl Parser<'tok, I, Token<'src>, Extra<'tok, 'src>> + Clone
where
    I: ValueInput<'tok, Token = Token<'src>, Span = SimpleSpan>,
{
    just(Token::Kw(keyword))
}

/// Panic-mode recovery for one statement. Consumes at least one token and never a `}` that
/// closes the enclosing block. Stops after a `;`, after a `{ … }` block (and a `;` right after
/// it), or before one of `stops` (keywords that start the next statement).
fn skip_statement<'tok, 'src: 'tok, I>(
    stops: Vec<Token<'src>>,
) -> impl Parser<'tok, I, SimpleSpan, Extra<'tok, 'src>> + Clone
where
    I: ValueInput<'tok, Token = Token<'src>, Span = SimpleSpan>,
{
    // Each bracket kind once: listing the opening pair among the others too would make
    // every nesting level try it twice, exponential in the depth.
    let group = |open: Token<'src>, close: Token<'src>, others: [(Token<'src>, Token<'src>); 2]| {
        nested_delimiters(open, close, others, |_| ())
    };
    let braces = (Token::LBrace, Token::RBrace);
    let parens = (Token::LParen, Token::RParen);
    let brackets = (Token::LBracket, Token::RBracket);
    let brace_block = group(braces.0, braces.1, [parens, brackets])
        .then(just(Token::Semi).or_not())
        .ignored();
    let inner = choice((
        group(parens.0, parens.1, [braces, brackets]),
        group(brackets.0, brackets.1, [braces, parens]),
    ));
    let mut stop_set = stops;
    stop_set.extend([Token::Semi, Token::RBrace, Token::LBrace]);
    let body = inner
        .clone()
        .or(any().and_is(none_of(stop_set)).ignored())
        .repeated();
    let tail = choice((just(Token::Semi).ignored(), brace_block.clone(), empty()));
    let first = inner.or(any()
        .and_is(none_of([Token::Semi, Token::RBrace, Token::LBrace]))
        .ignored());
    choice((
        just(Token::Semi).ignored(),
        brace_block,
        first.then(body).then(tail).ignored(),
    ))
    .map_with(|(), e| e.span())
}

/// A closing `}`; at the end of input (an unclosed block, reported by the lexer) it is assumed.
fn close_brace<'tok, 'src: 'tok, I>() -> impl Parser<'tok, I, (), Extra<'tok, 'src>> + Clone
where
    I: ValueInput<'tok, Token = Token<'src>, Span = SimpleSpan>,
{
    just(Token::RBrace)
        .ignored()
        .recover_with(via_parser(end()))
}

fn file_parser<'tok, 'src: 'tok, I>(
    file: FileId,
) -> impl Parser<'tok, I, Vec<Node<Item>>, Extra<'tok, 'src>> + Clone
where
    I: ValueInput<'tok, Token = Token<'src>, Span = SimpleSpan>,
{
    let span = move |s: SimpleSpan| Span::new(file, s.start, s.end);
    let ident = select! { Token::Ident(name) => name }
        .map_with(move |name: &str, e| Ident {
            name: name.to_string(),
            span: span(e.span()),
        })
        .labelled("a name");
    let ident_list = ident
        .clone()
        .separated_by(just(Token::Comma))
        .allow_trailing()
        .collect::<Vec<_>>();
    let semi = just(Token::Semi).labelled("`;`");

    let path = ident
        .clone()
        .separated_by(just(Token::PathSep))
        .at_least(1)
        .collect::<Vec<_>>()
        .map_with(move |segments, e| Path {
            segments,
            span: span(e.span()),
        })
        .labelled("a path");

    let lit = just(Token::Bang)
        .or_not()
        .then(ident.clone())
        .then(
            ident_list
                .clone()
                .delimited_by(just(Token::LParen), just(Token::RParen)),
        )
        .map_with(move |((bang, pred), args), e| Lit {
            positive: bang.is_none(),
            pred,
            args,
            span: span(e.span()),
        })
        .labelled("an atom like `p(a, b)`");
    let lit_list = lit
        .clone()
        .separated_by(just(Token::Comma))
        .at_least(1)
        .allow_trailing()
        .collect::<Vec<_>>();

    // Domain declarations.
    let tdecl = ident
        .clone()
        .then(just(Token::Colon).ignore_then(ident.clone()).or_not())
        .map(|(name, parent)| TypeDecl { name, parent });
    let types = kw(Keyword::Type)
        .ignore_then(
            tdecl
                .separated_by(just(Token::Comma))
                .at_least(1)
                .allow_trailing()
                .collect::<Vec<_>>(),
        )
        .then_ignore(semi.clone())
        .map(Decl::Types);
    let pred = kw(Keyword::Pred)
        .ignore_then(ident.clone())
        .then(
            ident_list
                .clone()
                .delimited_by(just(Token::LParen), just(Token::RParen)),
        )
        .then_ignore(semi.clone())
        .map_with(move |(name, params), e| {
            Decl::Pred(PredDecl {
                name,
                params,
                span: span(e.span()),
            })
        });

    let param = ident
        .clone()
        .then_ignore(just(Token::Colon))
        .then(ident.clone())
        .map_with(move |(name, ty), e| ParamDecl {
            name,
            ty,
            span: span(e.span()),
        });
    // Expressions, loosest first: `or`, `and`, `not`, comparisons (optionally `within`),
    // `+ -`, `* /`, prefix `-` and `!`, postfix `.name` and `[n]`.
    let number = select! { Token::Number(n) => n }.labelled("a number");
    let word = |w: &'static str| just(Token::Ident(w));
    let expr = recursive(|expr| {
        let args = expr
            .clone()
            .separated_by(just(Token::Comma))
            .allow_trailing()
            .collect::<Vec<_>>();
        let call = ident
            .clone()
            .then(
                args.clone()
                    .delimited_by(just(Token::LParen), just(Token::RParen)),
            )
            .map_with(move |(name, args), e| Expr {
                kind: ExprKind::Call(name, args),
                span: span(e.span()),
            });
        let operand = choice((
            number.map_with(move |n, e| Expr {
                kind: ExprKind::Number(n),
                span: span(e.span()),
            }),
            call,
            ident.clone().map(|i| Expr {
                span: i.span,
                kind: ExprKind::Name(i),
            }),
            args.delimited_by(just(Token::LBracket), just(Token::RBracket))
                .map_with(move |items, e| Expr {
                    kind: ExprKind::List(items),
                    span: span(e.span()),
                }),
            expr.clone()
                .delimited_by(just(Token::LParen), just(Token::RParen))
                .map_with(move |inner: Expr, e| Expr {
                    kind: inner.kind,
                    span: span(e.span()),
                }),
        ))
        .labelled("an expression")
        .boxed();
        let postfix = choice((
            just(Token::Dot)
                .ignore_then(ident.clone())
                .map(Postfix::Field),
            number
                .delimited_by(just(Token::LBracket), just(Token::RBracket))
                .map_with(move |n, e| Postfix::Index(n, span(e.span()))),
        ));
        let postfixed = operand
            .foldl(
                postfix.repeated().at_most(MAX_CHAIN),
                |e: Expr, p| match p {
                    Postfix::Field(name) => Expr {
                        span: e.span.to(name.span),
                        kind: ExprKind::Field(Box::new(e), name),
                    },
                    Postfix::Index(n, at) => Expr {
                        span: e.span.to(at),
                        kind: ExprKind::Index(Box::new(e), n, at),
                    },
                },
            )
            .boxed();
        let prefix = just(Token::Minus)
            .to(false)
            .or(just(Token::Bang).to(true))
            .map_with(move |not, e| (not, span(e.span())));
        let unary = prefix
            .repeated()
            .at_most(8)
            .foldr(postfixed, |(not, at): (bool, Span), e: Expr| Expr {
                span: at.to(e.span),
                kind: if not {
                    ExprKind::Not(Box::new(e))
                } else {
                    ExprKind::Neg(Box::new(e))
                },
            })
            .boxed();
        let product = unary
            .clone()
            .foldl(
                just(Token::Star)
                    .to(BinOp::Mul)
                    .or(just(Token::Slash).to(BinOp::Div))
                    .then(unary)
                    .repeated()
                    .at_most(MAX_CHAIN),
                bin,
            )
            .boxed();
        let sum = product
            .clone()
            .foldl(
                just(Token::Plus)
                    .to(BinOp::Add)
                    .or(just(Token::Minus).to(BinOp::Sub))
                    .then(product)
                    .repeated()
                    .at_most(MAX_CHAIN),
                bin,
            )
            .boxed();
        let cmp_op = choice((
            just(Token::Le).to(CmpOp::Le),
            just(Token::Ge).to(CmpOp::Ge),
            just(Token::Lt).to(CmpOp::Lt),
            just(Token::Gt).to(CmpOp::Gt),
            just(Token::EqEq).to(CmpOp::Eq),
            just(Token::NotEq).to(CmpOp::Ne),
        ));
        let compare = sum
            .clone()
            .then(
                cmp_op
                    .then(sum.clone())
                    .then(word("within").ignore_then(sum).or_not())
                    .or_not(),
            )
            .map(|(l, rest)| match rest {
                None => l,
                Some(((op, r), tol)) => Expr {
                    span: l.span.to(tol.as_ref().map_or(r.span, |t| t.span)),
                    kind: ExprKind::Compare(op, Box::new(l), Box::new(r), tol.map(Box::new)),
                },
            })
            .boxed();
        let negation = word("not")
            .map_with(move |_, e| span(e.span()))
            .repeated()
            .at_most(8)
            .foldr(compare, |at: Span, e: Expr| Expr {
                span: at.to(e.span),
                kind: ExprKind::Not(Box::new(e)),
            })
            .boxed();
        let conj = negation
            .clone()
            .foldl(
                word("and")
                    .to(BinOp::And)
                    .then(negation)
                    .repeated()
                    .at_most(MAX_CHAIN),
                bin,
            )
            .boxed();
        conj.clone()
            .foldl(
                word("or")
                    .to(BinOp::Or)
                    .then(conj)
                    .repeated()
                    .at_most(MAX_CHAIN),
                bin,
            )
            .boxed()
    })
    .boxed();
    let cond = expr.clone().map(to_cond).labelled("a condition").boxed();
    let cond_list = cond
        .clone()
        .separated_by(just(Token::Comma))
        .at_least(1)
        .allow_trailing()
        .collect::<Vec<_>>();
    let param_list = param
        .clone()
        .separated_by(just(Token::Comma))
        .allow_trailing()
        .collect::<Vec<_>>();
    let derive = kw(Keyword::Derive)
        .ignore_then(ident.clone())
        .then(
            param_list
                .clone()
                .delimited_by(just(Token::LParen), just(Token::RParen)),
        )
        .then(
            word("for")
                .ignore_then(
                    param
                        .clone()
                        .separated_by(just(Token::Comma))
                        .at_least(1)
                        .collect::<Vec<_>>(),
                )
                .or_not(),
        )
        .then_ignore(word("when").labelled("`when`"))
        .then(
            expr.clone()
                .separated_by(just(Token::Comma))
                .at_least(1)
                .allow_trailing()
                .collect::<Vec<_>>(),
        )
        .then_ignore(semi.clone())
        .map_with(move |(((pred, params), extra), conds), e| {
            Decl::Derive(DeriveDecl {
                pred,
                params,
                extra: extra.unwrap_or_default(),
                conds,
                span: span(e.span()),
            })
        })
        .boxed();
    let clause = choice((
        kw(Keyword::Uses)
            .ignore_then(ident_list.clone())
            .then_ignore(semi.clone())
            .map(Clause::Uses),
        kw(Keyword::Pre)
            .ignore_then(cond_list.clone())
            .then_ignore(semi.clone())
            .map(Clause::Pre),
        kw(Keyword::Eff)
            .ignore_then(lit_list.clone())
            .then_ignore(semi.clone())
            .map(Clause::Eff),
        kw(Keyword::Do)
            .map_with(move |_, e| span(e.span()))
            .then(
                select! { Token::DoBody(text) => text }
                    .map_with(move |text: &str, e| {
                        let outer: SimpleSpan = e.span();
                        (
                            text.to_string(),
                            Span::new(file, outer.start + 1, outer.end.saturating_sub(1)),
                        )
                    })
                    .labelled("a `{ … }` block"),
            )
            .map(|(keyword, (text, body_span))| {
                Clause::Do(DoBody {
                    text,
                    span: body_span,
                    keyword,
                })
            }),
    ))
    .labelled("a clause (`uses`, `pre`, `eff` or `do`)")
    .map(Node::Item)
    .recover_with(via_parser(
        skip_statement(vec![
            Token::Kw(Keyword::Uses),
            Token::Kw(Keyword::Pre),
            Token::Kw(Keyword::Eff),
            Token::Kw(Keyword::Do),
            Token::Kw(Keyword::Action),
            Token::Kw(Keyword::Pred),
            Token::Kw(Keyword::Type),
            Token::Kw(Keyword::Derive),
        ])
        .map(Node::Skipped),
    ));
    let action = kw(Keyword::Action)
        .ignore_then(ident.clone())
        .then(param_list.delimited_by(just(Token::LParen), just(Token::RParen)))
        .then(
            clause
                .repeated()
                .collect::<Vec<_>>()
                .delimited_by(just(Token::LBrace), close_brace()),
        )
        .map_with(move |((name, params), clauses), e| {
            let mut action = ActionDecl {
                name,
                params,
                uses: Vec::new(),
                pre: Vec::new(),
                eff: Vec::new(),
                bodies: Vec::new(),
                span: span(e.span()),
            };
            let mut skipped = Vec::new();
            for clause in clauses {
                match clause {
                    Node::Item(Clause::Uses(names)) => action.uses.extend(names),
                    Node::Item(Clause::Pre(conds)) => action.pre.extend(conds),
                    Node::Item(Clause::Eff(lits)) => action.eff.extend(lits),
                    Node::Item(Clause::Do(body)) => action.bodies.push(body),
                    Node::Skipped(s) => skipped.push(s),
                }
            }
            (Decl::Action(action), skipped)
        });

    let decl = choice((
        types.map(|d| (d, Vec::new())),
        pred.map(|d| (d, Vec::new())),
        derive.map(|d| (d, Vec::new())),
        action,
    ))
    .labelled("a declaration (`type`, `pred`, `derive` or `action`)")
    .map(|(decl, skipped)| (Some(decl), skipped))
    .recover_with(via_parser(
        skip_statement(vec![
            Token::Kw(Keyword::Type),
            Token::Kw(Keyword::Pred),
            Token::Kw(Keyword::Action),
            Token::Kw(Keyword::Derive),
        ])
        .map(|s| (None, vec![s])),
    ));
    let domain = kw(Keyword::Domain)
        .ignore_then(ident.clone())
        .then(
            decl.repeated()
                .collect::<Vec<_>>()
                .delimited_by(just(Token::LBrace), close_brace()),
        )
        .map_with(move |(name, decls), e| {
            let mut domain = Domain {
                name,
                types: Vec::new(),
                preds: Vec::new(),
                actions: Vec::new(),
                derives: Vec::new(),
                span: span(e.span()),
            };
            let mut skipped = Vec::new();
            for (decl, skips) in decls {
                skipped.extend(skips);
                match decl {
                    Some(Decl::Types(t)) => domain.types.extend(t),
                    Some(Decl::Pred(p)) => domain.preds.push(p),
                    Some(Decl::Action(a)) => domain.actions.push(a),
                    Some(Decl::Derive(d)) => domain.derives.push(d),
                    None => {}
                }
            }
            (Item::Domain(domain), skipped)
        });

    // Problem sections.
    let value = number
        .map(AttrValue::Number)
        .or(number
            .separated_by(just(Token::Comma))
            .allow_trailing()
            .collect::<Vec<_>>()
            .delimited_by(just(Token::LBracket), just(Token::RBracket))
            .map(AttrValue::List))
        .map_with(move |v, e| (v, span(e.span())))
        .labelled("a number or a list of numbers");
    let attr = ident
        .clone()
        .then_ignore(just(Token::Colon))
        .then(value)
        .map(|(name, (value, value_span))| Attr {
            name,
            value,
            value_span,
        });
    let attrs = attr
        .separated_by(just(Token::Comma))
        .allow_trailing()
        .collect::<Vec<_>>()
        .delimited_by(just(Token::LBrace), just(Token::RBrace));
    let object = ident
        .clone()
        .separated_by(just(Token::Comma))
        .at_least(1)
        .collect::<Vec<_>>()
        .then_ignore(just(Token::Colon))
        .then(ident.clone())
        .then(attrs.or_not())
        .then_ignore(semi.clone())
        .map(|((names, ty), attrs)| {
            Node::Item(ObjectDecl {
                names,
                ty,
                attrs: attrs.unwrap_or_default(),
            })
        })
        .labelled("an object like `a, b: tube;`")
        .recover_with(via_parser(skip_statement(Vec::new()).map(Node::Skipped)));
    let lit_line = lit_list
        .clone()
        .then_ignore(semi.clone())
        .map(Node::Item)
        .recover_with(via_parser(skip_statement(Vec::new()).map(Node::Skipped)));
    let lit_block = lit_line
        .repeated()
        .collect::<Vec<_>>()
        .delimited_by(just(Token::LBrace), close_brace());
    let section = choice((
        kw(Keyword::Objects)
            .ignore_then(
                object
                    .repeated()
                    .collect::<Vec<_>>()
                    .delimited_by(just(Token::LBrace), close_brace()),
            )
            .map(Section::Objects),
        kw(Keyword::Init)
            .ignore_then(lit_block.clone())
            .map(Section::Init),
        kw(Keyword::Goal).ignore_then(lit_block).map(Section::Goal),
    ))
    .labelled("a section (`objects`, `init` or `goal`)")
    .map(Node::Item)
    .recover_with(via_parser(
        skip_statement(vec![
            Token::Kw(Keyword::Objects),
            Token::Kw(Keyword::Init),
            Token::Kw(Keyword::Goal),
        ])
        .map(Node::Skipped),
    ));
    let problem = kw(Keyword::Problem)
        .ignore_then(ident.clone())
        .then_ignore(just(Token::Colon))
        .then(path.clone())
        .then(
            section
                .repeated()
                .collect::<Vec<_>>()
                .delimited_by(just(Token::LBrace), close_brace()),
        )
        .map_with(move |((name, domain), sections), e| {
            let mut problem = Problem {
                name,
                domain,
                objects: Vec::new(),
                init: Vec::new(),
                goal: Vec::new(),
                span: span(e.span()),
            };
            let mut skipped = Vec::new();
            for section in sections {
                match section {
                    Node::Item(Section::Objects(objects)) => {
                        for o in objects {
                            match o {
                                Node::Item(o) => problem.objects.push(o),
                                Node::Skipped(s) => skipped.push(s),
                            }
                        }
                    }
                    Node::Item(Section::Init(lines)) => {
                        collect_lines(lines, &mut problem.init, &mut skipped)
                    }
                    Node::Item(Section::Goal(lines)) => {
                        collect_lines(lines, &mut problem.goal, &mut skipped)
                    }
                    Node::Skipped(s) => skipped.push(s),
                }
            }
            (Item::Problem(problem), skipped)
        });

    let use_item = kw(Keyword::Use)
        .ignore_then(path)
        .then_ignore(semi)
        .map(|p| (Item::Use(p), Vec::new()));

    let item = choice((use_item, domain, problem))
        .labelled("an item (`use`, `domain` or `problem`)")
        .map(|(item, skipped)| (Some(item), skipped))
        .recover_with(via_parser(
            skip_statement(vec![
                Token::Kw(Keyword::Use),
                Token::Kw(Keyword::Domain),
                Token::Kw(Keyword::Problem),
            ])
            .map(|s| (None, vec![s])),
        ))
        // What statement recovery cannot start on, a `}` with nothing open or a `{` never
        // closed (the lexer reports both), is skipped a token at a time.
        .or(any().map_with(|_, e| (None, vec![e.span()])));

    item.repeated()
        .collect::<Vec<_>>()
        .then_ignore(end())
        .map(|items| {
            let mut nodes = Vec::new();
            for (item, skipped) in items {
                nodes.extend(skipped.into_iter().map(Node::Skipped));
                if let Some(item) = item {
                    nodes.push(Node::Item(item));
                }
            }
            nodes
        })
}

fn collect_lines(lines: Vec<Node<Vec<Lit>>>, into: &mut Vec<Lit>, skipped: &mut Vec<SimpleSpan>) {
    for line in lines {
        match line {
            Node::Item(lits) => into.extend(lits),
            Node::Skipped(s) => skipped.push(s),
        }
    }
}
