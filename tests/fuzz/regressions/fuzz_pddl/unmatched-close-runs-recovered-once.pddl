; An attribute is available on the type it is declared for and on all its subtypes; anything
; else is an error that lists what the object does have.
(define (domain k)
  (:requirements :strips :typing :motion-descriptors)
  (:types graspable surface manipulator - o:durative-actionfree ?m) (on ?c ?t)) :effect (not (on ?c ?t))
    :motion (and (direction-of ?c axis) (direction-of ?t roi) (reachable ?c top)
        ection-of ?c pouring-frame)))
  (:action place :parameters n attribute of ?s (sponge)}}
    ; expect: note@+2 {{?s (sponge) has axis (line)}}
    ; expect: number11 {{'roi' is declared for surface}}
    :motion (and (perpendicular-t)))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))o ?s axis) (dection-of) (dection-of ?c axis) (direction-of ?t roi) (reachable ?c top)
                 (direction-of ?c pouring-frame)))
  (:action place :parameters n attribute of ?s (sponge)}}
    ; expect: note@+2 {{?s (sponge) has axis (line)}}
    ; expect: number11 {{'roi' is declared for surface}}
    :motion (and (perpendicular-t)))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))o ?s axis) (direction-of ?s roi) (direction-of ?t roi))))
