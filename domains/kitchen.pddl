; The kitchen domain of the paper's user study (Behery & Lakemeyer, "Listings 1-5"), written
; as mdesc expects it: typed parameters, declared attributes and one :motion clause per action.
; The world that goes with it (objects bottle1 cup1 sponge1 table1 jaco, their geometry) is
; examples/kitchen/.
;
; Where it departs from the listings (domains/paper-listings.pddl has them verbatim):
;   all      typed parameters instead of the unary type predicates (sponge ?s), (table ?t).
;   pick     any graspable, not only the sponge; precondition (on ?o ?s) added, and the
;            listing's not(bound ?s ?_m) left out (a held object is not (on ?o ?s)).
;   place    any graspable; the effects of Listing 1 (on, free, not bound) with the :motion of
;            Listing 3, whose place has the effect (on ?s ?t) alone.
;   wipe     precondition (not (clean ?t)) added: wiping a clean table is not an action here.
;   pour     Listings 3 and 5 are two pours; this one joins them: (contains ?b ?l) from 3 and
;            (empty ?c) from 5 in the precondition, effect (not (empty ?c)) added, and both
;            motions in one :motion: direction-of the pouring frame (3) and the gate
;            (reachable ?c top) (5), which excludes pour while the cup's rim is out of reach.
;   stir     Listing 4 is left out: the kitchen has no pot or ladle.
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :motion-descriptors)

  (:types graspable surface manipulator liquid - object
          sponge bottle cup - graspable
          table - surface)

  (:predicates (free ?m - manipulator)
               (bound ?o - graspable ?m - manipulator)
               (on ?o - graspable ?s - surface)
               (clean ?t - table)
               (empty ?c - cup)
               (contains ?c - graspable ?l - liquid))

  ; Geometric attributes of objects, given by the world: what the descriptors measure against.
  (:attributes (axis ?o - graspable) - line       ; the object's long axis, for grasping
               (roi ?s - surface) - plane         ; the region of interest on a surface
               (top ?c - cup) - point             ; the rim's centre
               (pouring-frame ?c - cup) - frame)  ; where a bottle's spout should go

  ; Grasp an object standing on a surface: approach across its axis, toward it.
  (:action pick
    :parameters (?o - graspable ?s - surface ?m - manipulator)
    :precondition (and (free ?m) (on ?o ?s))
    :effect (and (bound ?o ?m) (not (on ?o ?s)) (not (free ?m)))
    :motion (and (perpendicular-to ?o axis) (direction-of ?o axis)))

  ; Put the held object down: straight down onto the surface's region.
  (:action place
    :parameters (?o - graspable ?s - surface ?m - manipulator)
    :precondition (bound ?o ?m)
    :effect (and (on ?o ?s) (free ?m) (not (bound ?o ?m)))
    :motion (and (perpendicular-to ?s roi) (direction-of ?s roi)))

  ; Wipe a dirty table with the held sponge: move within the table's plane.
  (:action wipe
    :parameters (?s - sponge ?t - table ?m - manipulator)
    :precondition (and (bound ?s ?m) (not (clean ?t)))
    :effect (clean ?t)
    :motion (and (parallel-to ?t roi) (direction-of ?t roi)))

  ; Pour the held bottle's liquid into an empty cup whose rim the arm can reach.
  (:action pour
    :parameters (?b - bottle ?c - cup ?l - liquid ?m - manipulator)
    :precondition (and (bound ?b ?m) (contains ?b ?l) (empty ?c))
    :effect (and (contains ?c ?l) (not (empty ?c)))
    :motion (and (direction-of ?c pouring-frame) (reachable ?c top))))
