; A file whose one list is not (define (domain|problem NAME) ...).
; expect: error[MD0010]@+1:1 {{expected (define (domain NAME) ...) or (define (problem NAME) ...)}}
(defne (domain d)
  (:predicates (p)))
