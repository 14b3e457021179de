; Ferry, written for asmplan's corpus from the published rules of the classic ferry domain:
; one ferry carries one car at a time between locations. This version uses a type hierarchy,
; `:equality` and `:negative-preconditions` so that the corpus exercises them (`either` is
; tested in lang/tests/pddl.rs: pddl-pyvalidator cannot read it).
(define (domain ferry)
  (:requirements :strips :typing :equality :negative-preconditions)
  (:types car - vehicle
          vehicle port - thing
          location)
  (:predicates (at ?c - car ?l - location)
               (at-ferry ?l - location)
               (on ?c - car)
               (empty-ferry))
  (:action sail
    :parameters (?from ?to - location)
    :precondition (and (at-ferry ?from) (not (= ?from ?to)))
    :effect (and (at-ferry ?to) (not (at-ferry ?from))))
  (:action board
    :parameters (?car - car ?loc - location)
    :precondition (and (at ?car ?loc) (at-ferry ?loc) (empty-ferry) (not (on ?car)))
    :effect (and (on ?car) (not (at ?car ?loc)) (not (empty-ferry))))
  (:action debark
    :parameters (?car - car ?loc - location)
    :precondition (and (on ?car) (at-ferry ?loc))
    :effect (and (at ?car ?loc) (empty-ferry) (not (on ?car)))))
