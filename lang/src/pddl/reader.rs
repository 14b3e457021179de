//! The reading context shared by the domain, problem and condition readers: the model being
//! built, name tables (lower-case), declared requirements and first uses of features, and the
//! diagnostics so far. Also typed lists (`a b - t`) and type resolution, `either` included.

use crate::codes;
use crate::diagnostic::Diagnostic;
use crate::model::{Domain, Object, ObjectId, PredId, Type, TypeId};
use crate::pddl::lexer::Pragma;
use crate::pddl::sexp::Sexp;
use crate::span::Span;
use indexmap::IndexMap;
use std::collections::{BTreeMap, BTreeSet};

/// A type as written after `-`: a name or `(either a b …)`.
#[derive(Clone, Debug)]
pub enum TypeSpec {
    Name(String, Span),
    Either(Vec<(String, Span)>, Span),
}

/// One entry of a typed list: `?x` or `a`, with the type written after its group's `-`.
#[derive(Clone, Debug)]
pub struct TypedName {
    pub name: String,
    pub span: Span,
    pub ty: Option<TypeSpec>,
}

/// Language features whose use should be declared in `:requirements`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Feature {
    Typing,
    NegativePreconditions,
    Equality,
    /// Functions other than `total-cost`, and numeric comparisons.
    NumericFluents,
}

impl Feature {
    pub fn requirement(self) -> &'static str {
        match self {
            Feature::Typing => ":typing",
            Feature::NegativePreconditions => ":negative-preconditions",
            Feature::Equality => ":equality",
            Feature::NumericFluents => ":numeric-fluents",
        }
    }
}

pub struct Reader {
    pub diags: Vec<Diagnostic>,
    pub domain: Domain,
    /// Domain constants first, then problem objects.
    pub objects: Vec<Object>,
    pub type_ids: BTreeMap<String, TypeId>,
    pub pred_ids: BTreeMap<String, PredId>,
    pub object_ids: BTreeMap<String, ObjectId>,
    /// Where each action name was first defined (also actions dropped for their errors).
    pub action_spans: BTreeMap<String, Span>,
    either_ids: BTreeMap<Vec<TypeId>, TypeId>,
    /// Requirements declared in the domain or problem, with what they imply.
    pub declared: BTreeSet<String>,
    /// The first place each feature was used.
    pub used: BTreeMap<Feature, Span>,
    /// Action costs are being ignored (`:action-costs` declared, or `total-cost` met).
    pub costs: bool,
    pub pragmas: Vec<Pragma>,
    /// Numeric functions of one object, read as attributes (`pddl/numeric.rs`): name → attribute,
    /// the type of its argument, where it was declared.
    pub functions: BTreeMap<String, (crate::model::AttrId, TypeId, Span)>,
    /// Numeric comparisons of the precondition being read, for the action's `num_pre`.
    pub num_pre: Vec<crate::model::NumCond>,
}

impl Reader {
    pub fn new(domain_span: Span) -> Reader {
        let mut type_ids = BTreeMap::new();
        type_ids.insert("object".to_string(), TypeId(0));
        Reader {
            diags: Vec::new(),
            domain: Domain {
                rules: Vec::new(),
                attrs: Vec::new(),
                name: String::new(),
                span: domain_span,
                types: vec![Type {
                    name: "object".to_string(),
                    parents: Vec::new(),
                    span: domain_span,
                }],
                preds: Vec::new(),
                actions: Vec::new(),
            },
            objects: Vec::new(),
            type_ids,
            pred_ids: BTreeMap::new(),
            object_ids: BTreeMap::new(),
            action_spans: BTreeMap::new(),
            either_ids: BTreeMap::new(),
            declared: BTreeSet::new(),
            used: BTreeMap::new(),
            costs: false,
            pragmas: Vec::new(),
            functions: BTreeMap::new(),
            num_pre: Vec::new(),
        }
    }

    /// Report a diagnostic of `code` (an error or a warning, as the code says) at `span`.
    pub fn report(
        &mut self,
        code: codes::Code,
        message: impl Into<String>,
        span: Span,
    ) -> &mut Diagnostic {
        self.push(Diagnostic::new(code, message, span))
    }

    fn push(&mut self, mut d: Diagnostic) -> &mut Diagnostic {
        if d.primary.message.is_empty() {
            d.primary.message = default_label(d.code).to_string();
        }
        self.diags.push(d);
        let last = self.diags.len() - 1;
        &mut self.diags[last]
    }

    /// Something is not where PDDL expects it.
    pub fn malformed(&mut self, expected: &str, found: &Sexp) {
        let msg = format!("expected {expected}, found {}", found.describe());
        self.report(codes::E0404, msg, found.span()).primary.message =
            format!("expected {expected}");
    }

    /// A construct asmplan does not read, named at its place.
    pub fn unsupported(&mut self, what: &str, requirement: &str, span: Span) {
        let msg = format!("{what} is not supported");
        let hint = format!(
            "asmplan reads STRIPS with :typing, :negative-preconditions and :equality; {what} needs {requirement}"
        );
        let d = self.report(codes::E0405, msg, span);
        d.primary.message = "unsupported".to_string();
        d.hint = Some(hint);
    }

    pub fn note_use(&mut self, feature: Feature, span: Span) {
        self.used.entry(feature).or_insert(span);
    }

    /// A name that is not a variable or keyword (names of types, objects, predicates…).
    pub fn plain_name(&mut self, s: &Sexp, what: &str) -> Option<(String, Span)> {
        match s {
            Sexp::Word(w, span) if !w.starts_with('?') && !w.starts_with(':') && w != "-" => {
                Some((w.clone(), *span))
            }
            Sexp::Word(..) | Sexp::List(..) => {
                self.malformed(what, s);
                None
            }
        }
    }

    /// Parse `a b - t c - (either u v) d`. With `vars`, every name must be a `?variable`.
    pub fn typed_list(&mut self, items: &[Sexp], vars: bool) -> Vec<TypedName> {
        let what = if vars {
            "a variable such as `?x`"
        } else {
            "a name"
        };
        let mut out: Vec<TypedName> = Vec::new();
        let mut group_start = 0;
        let mut i = 0;
        while let Some(item) = items.get(i) {
            i += 1;
            if item.word() == Some("-") {
                self.note_use(Feature::Typing, item.span());
                let spec = match items.get(i) {
                    Some(t) => {
                        i += 1;
                        self.type_spec(t)
                    }
                    None => {
                        self.report(codes::E0404, "expected a type after `-`", item.span())
                            .primary
                            .message = "a type name should follow".to_string();
                        None
                    }
                };
                if group_start == out.len() {
                    self.report(
                        codes::E0404,
                        format!("expected {what} before `-`"),
                        item.span(),
                    );
                }
                for entry in out.iter_mut().skip(group_start) {
                    entry.ty = spec.clone();
                }
                group_start = out.len();
                continue;
            }
            let ok = match item {
                Sexp::Word(w, _) if vars => w.starts_with('?') && w.len() > 1,
                Sexp::Word(w, _) => !w.starts_with('?') && !w.starts_with(':'),
                Sexp::List(..) => false,
            };
            match (ok, item) {
                (true, Sexp::Word(w, span)) => out.push(TypedName {
                    name: w.clone(),
                    span: *span,
                    ty: None,
                }),
                _ => self.malformed(what, item),
            }
        }
        out
    }

    fn type_spec(&mut self, s: &Sexp) -> Option<TypeSpec> {
        match s {
            Sexp::List(items, span) if s.head() == Some("either") => {
                let mut members = Vec::new();
                for m in items.iter().skip(1) {
                    if let Some(n) = self.plain_name(m, "a type name") {
                        members.push(n);
                    }
                }
                if members.is_empty() {
                    self.report(codes::E0404, "`(either)` names no type", *span);
                    return None;
                }
                Some(TypeSpec::Either(members, *span))
            }
            Sexp::List(..) | Sexp::Word(..) => self
                .plain_name(s, "a type name or `(either …)`")
                .map(|(n, sp)| TypeSpec::Name(n, sp)),
        }
    }

    /// The type an entry is declared with: `object` when none is written.
    /// `either` is accepted only where `allow_either` (parameters of predicates and actions).
    pub fn resolve_type(&mut self, spec: &Option<TypeSpec>, allow_either: bool) -> Option<TypeId> {
        match spec {
            None => Some(TypeId(0)),
            Some(TypeSpec::Name(n, span)) => self.type_named(n, *span),
            Some(TypeSpec::Either(members, span)) => {
                if !allow_either {
                    self.unsupported(
                        "`either` in the type of an object",
                        "a type of its own",
                        *span,
                    );
                    return None;
                }
                let mut ids = Vec::new();
                for (n, s) in members {
                    ids.push(self.type_named(n, *s)?);
                }
                ids.sort();
                ids.dedup();
                match ids.as_slice() {
                    [one] => Some(*one),
                    _ => Some(self.either_type(ids, *span)),
                }
            }
        }
    }

    pub fn type_named(&mut self, name: &str, span: Span) -> Option<TypeId> {
        match self.type_ids.get(name) {
            Some(&t) => Some(t),
            None => {
                let hint = if self.domain.types.len() <= 1 {
                    "the domain declares no types: declare them in `(:types …)`".to_string()
                } else {
                    // The first few only: this hint may repeat for every use of many types.
                    let names: Vec<&str> = self
                        .domain
                        .types
                        .iter()
                        .take(12)
                        .map(|t| t.name.as_str())
                        .collect();
                    let more = self.domain.types.len().saturating_sub(12);
                    match more {
                        0 => format!("declared types: {}", names.join(", ")),
                        _ => format!("declared types: {} and {more} more", names.join(", ")),
                    }
                };
                self.report(codes::E0407, format!("unknown type `{name}`"), span)
                    .hint = Some(hint);
                None
            }
        }
    }

    /// The synthetic type for `(either a b)`: a parent of each member, itself under `object`.
    fn either_type(&mut self, members: Vec<TypeId>, span: Span) -> TypeId {
        if let Some(&t) = self.either_ids.get(&members) {
            return t;
        }
        let names: Vec<&str> = members
            .iter()
            .map(|&m| self.domain.ty(m).name.as_str())
            .collect();
        let id = TypeId(self.domain.types.len() as u32);
        self.domain.types.push(Type {
            name: format!("(either {})", names.join(" ")),
            parents: vec![TypeId(0)],
            span,
        });
        for &m in &members {
            if let Some(t) = self.domain.types.get_mut(m.idx()) {
                t.parents.push(id);
            }
        }
        self.either_ids.insert(members, id);
        id
    }

    /// Declare an object (a domain constant or a problem object).
    pub fn add_object(&mut self, name: &str, span: Span, ty: TypeId) {
        if let Some(&old) = self.object_ids.get(name) {
            let old_obj = &self.objects[old.idx()];
            let old_span = old_obj.span;
            if old_obj.ty == ty {
                self.report(
                    codes::W0406,
                    format!("`{name}` is declared twice; the second is ignored"),
                    span,
                )
                .secondary
                .push(crate::diagnostic::Label {
                    span: old_span,
                    message: "first declared here".to_string(),
                });
            } else {
                let d = self.report(
                    codes::E0412,
                    format!("`{name}` is declared twice with different types"),
                    span,
                );
                d.secondary.push(crate::diagnostic::Label {
                    span: old_span,
                    message: "first declared here".to_string(),
                });
            }
            return;
        }
        let id = ObjectId(self.objects.len() as u32);
        self.objects.push(Object {
            name: name.to_string(),
            ty,
            attrs: IndexMap::new(),
            span,
        });
        self.object_ids.insert(name.to_string(), id);
    }

    /// Report a name defined twice (types, predicates, actions, parameters).
    pub fn duplicate(&mut self, what: &str, name: &str, span: Span, first: Span) {
        self.report(
            codes::E0412,
            format!("{what} `{name}` is defined twice"),
            span,
        )
        .secondary
        .push(crate::diagnostic::Label {
            span: first,
            message: "first defined here".to_string(),
        });
    }
}

/// The text under a diagnostic's span when its reader gave none.
fn default_label(code: &str) -> &'static str {
    const LABELS: &[(codes::Code, &str)] = &[
        (codes::E0404, "not expected here"),
        (codes::E0405, "unsupported"),
        (codes::E0406, "unknown requirement"),
        (codes::E0407, "no such type"),
        (codes::E0408, "no such predicate"),
        (codes::E0409, "wrong number of arguments"),
        (codes::E0410, "not a parameter of this action"),
        (codes::E0411, "not declared"),
        (codes::E0412, "defined again here"),
        (codes::E0413, "type does not fit"),
        (codes::E0415, "in a cycle"),
        (codes::W0401, "not supported"),
        (codes::W0402, "ignored"),
        (codes::W0405, "ignored"),
        (codes::W0406, "ignored"),
        (codes::W0403, "another domain"),
        (codes::W0404, "requirement not declared"),
    ];
    LABELS
        .iter()
        .find(|(c, _)| c.code == code)
        .map_or("here", |&(_, label)| label)
}
