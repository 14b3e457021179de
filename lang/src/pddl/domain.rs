//! The sections of `(define (domain …) …)`: requirements, types, constants, predicates,
//! functions (cost functions only) and actions, read in that order whatever order the file
//! uses; every construct outside STRIPS is refused by name at its place.

use crate::codes;
use crate::model::{Action, Param, Predicate, Type, TypeId};
use crate::pddl::reader::{Feature, Reader};
use crate::pddl::sexp::Sexp;
use crate::span::Span;

impl Reader {
    /// Read a domain definition: `items` are the elements of `(define (domain NAME) …)`.
    pub fn domain(&mut self, items: &[Sexp]) {
        let sections: Vec<&Sexp> = items.iter().skip(2).collect();
        let keyed = |key: &str| -> Vec<&Sexp> {
            sections
                .iter()
                .copied()
                .filter(|s| s.head() == Some(key))
                .collect()
        };
        for s in keyed(":requirements") {
            if let Some(l) = s.list() {
                self.requirements(l);
            }
        }
        for s in keyed(":types") {
            if let Some(l) = s.list() {
                self.types(l, s.span());
            }
        }
        for s in keyed(":constants") {
            if let Some(l) = s.list() {
                self.objects_section(l);
            }
        }
        for s in keyed(":predicates") {
            if let Some(l) = s.list() {
                self.predicates(l);
            }
        }
        for s in keyed(":functions") {
            if let Some(l) = s.list() {
                self.functions(l);
            }
        }
        for s in &sections {
            match s.head() {
                Some(":requirements" | ":types" | ":constants" | ":predicates" | ":functions") => {}
                Some(":action") => self.action(s),
                Some(":durative-action") => {
                    self.unsupported("a durative action", ":durative-actions", s.span())
                }
                Some(":derived") => {
                    self.unsupported("a derived predicate", ":derived-predicates", s.span())
                }
                Some(":constraints") => {
                    self.unsupported("`(:constraints …)`", ":constraints", s.span())
                }
                Some(":process" | ":event") => {
                    self.unsupported("a process or event", ":time", s.span())
                }
                Some(":extends" | ":timeless" | ":axiom" | ":safety") => {
                    let what = format!("`({} …)`", s.head().unwrap_or_default());
                    self.unsupported(&what, "PDDL 1.2 extensions", s.span());
                }
                _ => self.malformed(
                    "a domain section such as `(:predicates …)` or `(:action …)`",
                    s,
                ),
            }
        }
    }

    /// `(:types a b - c c - d)`: a type's parent may be declared later or not at all.
    fn types(&mut self, items: &[Sexp], span: Span) {
        self.note_use(Feature::Typing, span);
        let entries = self.typed_list(items.get(1..).unwrap_or_default(), false);
        let mut parents: Vec<(TypeId, crate::pddl::reader::TypeSpec)> = Vec::new();
        for e in entries {
            let id = self.declare_type(&e.name, e.span);
            if let Some(spec) = e.ty {
                parents.push((id, spec));
            }
        }
        for (child, spec) in parents {
            let parent = match &spec {
                crate::pddl::reader::TypeSpec::Name(n, s) => self.declare_type(n, *s),
                crate::pddl::reader::TypeSpec::Either(_, s) => {
                    self.unsupported(
                        "`either` as the parent of a type",
                        "a single parent type",
                        *s,
                    );
                    continue;
                }
            };
            if child == TypeId(0) {
                continue;
            }
            if let Some(t) = self.domain.types.get_mut(child.idx())
                && !t.parents.contains(&parent)
            {
                t.parents.push(parent);
            }
        }
        // Declared types without a parent sit under `object`; a cycle is cut there too.
        for i in 1..self.domain.types.len() {
            let id = TypeId(i as u32);
            let cyclic = self.domain.types[i]
                .parents
                .iter()
                .any(|&p| self.domain.is_subtype(p, id));
            if cyclic {
                let span = self.domain.types[i].span;
                let name = self.domain.types[i].name.clone();
                self.report(
                    codes::E0415,
                    format!("type `{name}` is its own ancestor"),
                    span,
                )
                .hint = Some("the `:types` hierarchy must not loop".to_string());
                self.domain.types[i].parents = vec![TypeId(0)];
            }
            if self.domain.types[i].parents.is_empty() {
                self.domain.types[i].parents.push(TypeId(0));
            }
        }
    }

    fn declare_type(&mut self, name: &str, span: Span) -> TypeId {
        if let Some(&t) = self.type_ids.get(name) {
            return t;
        }
        let id = TypeId(self.domain.types.len() as u32);
        self.domain.types.push(Type {
            name: name.to_string(),
            parents: Vec::new(),
            span,
        });
        self.type_ids.insert(name.to_string(), id);
        id
    }

    /// `(:constants …)` or `(:objects …)`.
    pub fn objects_section(&mut self, items: &[Sexp]) {
        for e in self.typed_list(items.get(1..).unwrap_or_default(), false) {
            if let Some(ty) = self.resolve_type(&e.ty, false) {
                self.add_object(&e.name, e.span, ty);
            }
        }
    }

    fn predicates(&mut self, items: &[Sexp]) {
        for p in items.iter().skip(1) {
            let Some(parts) = p.list() else {
                self.malformed("a predicate declaration such as `(at ?x ?y)`", p);
                continue;
            };
            let Some((name, name_span)) = parts
                .first()
                .and_then(|n| self.plain_name(n, "a predicate name"))
            else {
                if parts.is_empty() {
                    self.malformed("a predicate declaration such as `(at ?x ?y)`", p);
                }
                continue;
            };
            let mut param_names = Vec::new();
            let mut params = Vec::new();
            // Repeated names (logistics' `(in ?obj ?obj)`) are accepted: only the arity counts.
            for e in self.typed_list(parts.get(1..).unwrap_or_default(), true) {
                params.push(self.resolve_type(&e.ty, true).unwrap_or(TypeId(0)));
                param_names.push(e.name);
            }
            if let Some(&old) = self.pred_ids.get(&name) {
                let first = self.domain.pred(old).span;
                self.duplicate("predicate", &name, name_span, first);
                continue;
            }
            self.pred_ids.insert(
                name.clone(),
                crate::model::PredId(self.domain.preds.len() as u32),
            );
            self.domain.preds.push(Predicate {
                name,
                param_names,
                params,
                span: p.span(),
            });
        }
    }

    /// Action-cost functions are accepted (and ignored); a function of one object is read as an
    /// attribute (`pddl/numeric.rs`); any other is refused at its place.
    fn functions(&mut self, items: &[Sexp]) {
        let mut i = 1;
        while let Some(f) = items.get(i) {
            i += 1;
            if f.word() == Some("-") {
                i += 1; // The function type, `number`.
                continue;
            }
            match f.head() {
                Some("total-cost") => {
                    if !self.costs {
                        self.costs = true;
                        self.report(codes::W0402, "`total-cost` is ignored: plans are found as if every action cost the same", f.span())
                            .hint = Some("declare `:action-costs`; its effects and `:metric` are dropped".to_string());
                    }
                }
                Some(_) => self.numeric_function(f),
                None => self.malformed("a function declaration such as `(total-cost)`", f),
            }
        }
    }

    fn action(&mut self, s: &Sexp) {
        let items = s.list().unwrap_or_default();
        let Some((name, name_span)) = items
            .get(1)
            .and_then(|n| self.plain_name(n, "an action name"))
        else {
            if items.len() < 2 {
                self.report(codes::E0404, "an action needs a name", s.span());
            }
            return;
        };
        let errors_before = self.diags.iter().filter(|d| d.is_error()).count();
        let mut action = Action {
            num_pre: Vec::new(),
            name: name.clone(),
            name_span,
            span: s.span(),
            params: Vec::new(),
            uses: Vec::new(),
            pre: Vec::new(),
            eff: Vec::new(),
            body: None,
        };
        let mut fields: Vec<(&str, &Sexp)> = Vec::new();
        let mut i = 2;
        while let Some(key) = items.get(i) {
            match key.word().filter(|k| k.starts_with(':')) {
                Some(k) => match items.get(i + 1) {
                    Some(v) if v.word().is_none_or(|w| !w.starts_with(':')) => {
                        if let Some((_, first)) = fields.iter().find(|(f, _)| *f == k) {
                            let first = first.span();
                            self.duplicate("field", k, key.span(), first);
                        } else {
                            fields.push((k, v));
                        }
                        i += 2;
                    }
                    _ => {
                        self.report(codes::E0404, format!("`{k}` needs a value"), key.span());
                        i += 1;
                    }
                },
                None => {
                    self.malformed("an action field such as `:parameters`", key);
                    i += 1;
                }
            }
        }
        for (k, v) in &fields {
            if *k == ":parameters" {
                self.parameters(&mut action, v);
            }
        }
        self.uses_pragmas(&mut action);
        for (k, v) in fields {
            match k {
                ":parameters" => {}
                ":precondition" => {
                    let params = action.params.clone();
                    self.num_pre.clear();
                    self.precondition(v, Some(&params), &mut action.pre);
                    action.num_pre.append(&mut self.num_pre);
                }
                ":effect" => {
                    let params = action.params.clone();
                    self.effect(v, &params, &mut action.eff);
                }
                ":vars" => self.unsupported("`:vars`", "PDDL 1.2 extensions", v.span()),
                ":duration" | ":condition" => {
                    self.unsupported("a durative action field", ":durative-actions", v.span())
                }
                other => {
                    let msg = format!("unknown action field `{other}`");
                    self.report(codes::E0404, msg, v.span()).hint = Some(
                        "an action has `:parameters`, `:precondition` and `:effect`".to_string(),
                    );
                }
            }
        }
        if let Some(&first) = self.action_spans.get(&name) {
            self.duplicate("action", &name, name_span, first);
            return;
        }
        self.action_spans.insert(name.clone(), name_span);
        let errors_after = self.diags.iter().filter(|d| d.is_error()).count();
        if errors_after == errors_before {
            self.domain.actions.push(action);
        }
    }

    fn parameters(&mut self, action: &mut Action, v: &Sexp) {
        let Some(items) = v.list() else {
            self.malformed("a parameter list such as `(?x ?y - t)`", v);
            return;
        };
        for e in self.typed_list(items, true) {
            let ty = self.resolve_type(&e.ty, true).unwrap_or(TypeId(0));
            if let Some(old) = action.params.iter().find(|p| p.name == e.name) {
                let first = old.span;
                self.duplicate("parameter", &e.name, e.span, first);
                continue;
            }
            action.params.push(Param {
                name: e.name,
                ty,
                span: e.span,
            });
        }
    }

    /// `; asmplan: uses ?r` comments inside the action mark its exclusive resources (written
    /// by `pddl::write`, so that `.asm` → PDDL → model keeps `uses`; other planners ignore them).
    fn uses_pragmas(&mut self, action: &mut Action) {
        let inside: Vec<_> = self
            .pragmas
            .iter()
            .filter(|p| {
                p.span.file == action.span.file
                    && p.span.start >= action.span.start
                    && p.span.end <= action.span.end
            })
            .cloned()
            .collect();
        for p in inside {
            let Some(vars) = p.text.strip_prefix("uses") else {
                self.report(
                    codes::W0406,
                    "unknown `asmplan:` comment; it is ignored",
                    p.span,
                );
                continue;
            };
            for var in vars.split_whitespace() {
                match action.params.iter().position(|q| q.name == var) {
                    Some(i) if !action.uses.contains(&(i as u32)) => action.uses.push(i as u32),
                    Some(_) => {}
                    None => {
                        self.report(
                            codes::E0410,
                            format!("`{var}` is not a parameter of this action"),
                            p.span,
                        );
                    }
                }
            }
        }
    }
}
