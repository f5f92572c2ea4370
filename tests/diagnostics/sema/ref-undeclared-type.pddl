; An unknown type is reported once per written occurrence (in `?a ?b - spnge` the one `spnge`
; types both); the parameters it types raise no mismatch errors afterwards.
(define (domain d)
  (:requirements :strips :typing)
  (:types graspable - object sponge - graspable)
  (:predicates (held ?g - graspable))
  ; expect: error[MD0202]@+1 {{unknown type 'spnge'; did you mean 'sponge'?}}
  (:action squeeze :parameters (?a ?b - spnge)
    :precondition (and (held ?a) (held ?b))
    :effect (not (held ?a))))
