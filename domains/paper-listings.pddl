; The PDDL of Behery & Lakemeyer's motion-descriptor paper, Listings 1-5, verbatim, inside a
; domain that declares what they use. The listings are how people write these files; each
; construct of the paper's dialect (language.md section 4) gets a diagnostic that says what
; to write instead, most with a fix-it:
;
;   mdesc lint domains/paper-listings.pddl          show them
;   mdesc lint --fix domains/paper-listings.pddl    apply the certain fix-its
;
; Only the wrapping parentheses around each listing (the paper prints `:action ...` without
; them) and the declarations below are not from the paper. Listings 1 and 3 both define
; `place`, Listings 3 and 5 both define `pour`: the duplicates are reported as such.
(define (domain paper-listings)
  (:requirements :strips :typing :negative-preconditions :motion-descriptors)
  (:types graspable surface manipulator liquid pot - object
          sponge bottle cup ladle - graspable
          table - surface)
  ; The listings type their parameters with unary predicates named like the types,
  ; (sponge ?s); mdesc infers the parameter's type from them.
  (:predicates (free ?m) (bound ?o ?m) (on ?o ?s) (clean ?t) (empty ?c) (contains ?c ?l)
               (sponge ?x) (table ?x) (manipulator ?x) (bottle ?x) (cup ?x) (liquid ?x)
               (pot ?x) (ladle ?x))
  (:attributes (axis ?o - graspable) - line
               (roi ?s - surface) - plane
               (pouring-frame ?c - cup) - frame
               (top ?c - cup) - point
               (frame ?p - pot) - frame)

  ; Listing 1: PDDL definition for the picking action.
  (

:action place
:parameters (?s ?t ?m)
:precondition (and (sponge ?s)
                  (table ?t)
                  (manipulator ?m)
                  (bound ?s ?m))
:effect ((on ?s ?t)
         (free (manip))
         not(bound ?s ?m))

  )

  ; Listing 2: PDDL definition for the picking action including the motion extension.
  (

:action pick
:parameters (?s ?t ?m)
:precondition (and (free ?m)
                  (sponge ?s)
                  (table ?t)
                  (manipulator ?m)
                  not(bound ?s ?_m))
:effect ((bound ?s ?m)
         not (on (?s ?t))
         not (free (?m)))
:motion ((direction-of ?s axis)
         (perpendicular-to ?s axis))

  )

  ; Listing 3: The PDDL definitions used in our study for the wipe, place, and pour actions
  ; including the motion extension.
  (

:action wipe
:parameters (?s ?t ?m)
:precondition (and (bound ?s ?m)
                  (sponge ?s)
                  (table ?t)
                  (manipulator ?m))
:effect (clean ?t)
:motion ((parallel-to ?t roi) (direction-of ?t roi))

  ) (

:action place
:parameters (?s ?t ?m)
:precondition (and (bound ?s ?m)
                  (sponge ?s)
                  (table ?t)
                  (manipulator ?m))
:effect (on ?s ?t)
:motion ((perpendicular-to ?t roi) (direction-of ?t roi))

  ) (

:action pour
:parameters (?b ?c ?l ?m)
:precondition (and (bound ?b ?m)
                  (contains ?b ?l)
                  (bottle ?b)
                  (cup ?c)
                  (liquid ?l)
                  (manipulator ?m))
:effect (contains ?c ?l)
:motion (direction-of ?c pouring-frame)

  )

  ; Listing 4: PDDL definition for the stirring action.
  (
:action stir
:parameters (?l ?p ?m)
:precondition (and (bound ?l ?m)
  (pot ?p)
  (manipulator ?m)
  (ladle ?l))
:motion (rotate-around ?p ?frame)
  )

  ; Listing 5: PDDL definition for the pour action.
  (
:action pour
:parameters (?b ?c ?l ?m)
:precondition (and (bound ?b ?m)
  (empty ?c)
  (bottle ?b)
  (cup ?c)
  (liquid ?l)
  (manipulator ?m))
:effect (contains ?c ?l)
:motion (reachable ?c top)
  )

  ; Not from the paper: a descriptor call without its attribute, as the study's participants
  ; also wrote them (language.md section 4).
  (:action scrub
    :parameters (?s ?t ?m)
    :precondition (and (bound ?s ?m) (sponge ?s) (table ?t) (manipulator ?m))
    :effect (clean ?t)
    :motion (direction-of ?s)))
