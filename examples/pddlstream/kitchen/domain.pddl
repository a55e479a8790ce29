; PDDLStream's 2-D kitchen example, written for this project: a gripper makes coffee with cream
; and sugar in a cup on a coaster. Every geometric relation (grasps, controls, the poses to pour,
; scoop, dump, stir, push or stack from) is a stream output; the example runs them as debug
; streams, so this is a symbolic problem of long plans over many stream outputs.
(define (domain kitchen2d)
  (:requirements :strips :equality :negative-preconditions :existential-preconditions
                 :derived-predicates :action-costs)
  (:predicates
    ; static
    (IsGripper ?gr) (IsCup ?c) (IsStirrer ?s) (IsSpoon ?s) (IsBlock ?b) (IsPourable ?c)
    (IsPose ?o ?p) (IsGrasp ?o ?g) (IsControl ?u) (Stackable ?c ?b) (TableSupport ?p)
    (CanGrasp ?gr ?p ?o ?p2 ?g ?u) (BelowFaucet ?gr ?p ?c ?g)
    (CanPour ?gr ?p ?c ?g ?k ?p2 ?u) (Motion ?gr ?p ?p2 ?u)
    (CanScoop ?gr ?p ?p2 ?s ?g ?k ?p3 ?u) (CanDump ?gr ?p ?p3 ?s ?g ?k ?p2 ?u)
    (CanStir ?gr ?p ?s ?g ?k ?p2 ?u) (CanPush ?gr ?p ?p2 ?b ?p3 ?p4 ?u)
    (BlockSupport ?c ?p ?b ?p2)
    ; fluent
    (AtPose ?o ?p) (Grasped ?o ?g) (Empty ?gr) (CanMove ?gr) (Clear ?b)
    (HasCoffee ?c) (HasSugar ?c) (HasCream ?c) (Mixed ?c) (Scooped ?c)
    ; derived
    (Holding ?o) (On ?c ?b))

  (:action move
    :parameters (?gr ?p ?p2 ?u)
    :precondition (and (Motion ?gr ?p ?p2 ?u) (AtPose ?gr ?p))
    :effect (and (AtPose ?gr ?p2) (not (AtPose ?gr ?p)) (not (CanMove ?gr))
                 (increase (total-cost) 1)))
  (:action push
    :parameters (?gr ?p ?p2 ?b ?p3 ?p4 ?u)
    :precondition (and (CanPush ?gr ?p ?p2 ?b ?p3 ?p4 ?u) (AtPose ?gr ?p) (AtPose ?b ?p3)
                       (Empty ?gr) (Clear ?b))
    :effect (and (AtPose ?gr ?p2) (AtPose ?b ?p4) (CanMove ?gr) (not (AtPose ?gr ?p))
                 (not (AtPose ?b ?p3)) (increase (total-cost) 1)))
  (:action pick
    :parameters (?gr ?p ?o ?p2 ?g ?u)
    :precondition (and (CanGrasp ?gr ?p ?o ?p2 ?g ?u) (AtPose ?gr ?p) (AtPose ?o ?p2)
                       (Empty ?gr) (TableSupport ?p2))
    :effect (and (Grasped ?o ?g) (CanMove ?gr) (not (AtPose ?o ?p2)) (not (Empty ?gr))
                 (increase (total-cost) 1)))
  (:action place
    :parameters (?gr ?p ?o ?p2 ?g ?u)
    :precondition (and (CanGrasp ?gr ?p ?o ?p2 ?g ?u) (AtPose ?gr ?p) (TableSupport ?p2)
                       (Grasped ?o ?g) (not (Scooped ?o)))
    :effect (and (AtPose ?o ?p2) (Empty ?gr) (CanMove ?gr) (not (Grasped ?o ?g))
                 (increase (total-cost) 1)))
  (:action stack
    :parameters (?gr ?p ?c ?p2 ?g ?b ?p3 ?u)
    :precondition (and (CanGrasp ?gr ?p ?c ?p2 ?g ?u) (BlockSupport ?c ?p2 ?b ?p3)
                       (AtPose ?gr ?p) (Grasped ?c ?g) (AtPose ?b ?p3) (Clear ?b))
    :effect (and (AtPose ?c ?p2) (Empty ?gr) (CanMove ?gr) (not (Grasped ?c ?g))
                 (not (Clear ?b)) (increase (total-cost) 1)))
  (:action fill
    :parameters (?gr ?p ?c ?g)
    :precondition (and (BelowFaucet ?gr ?p ?c ?g) (AtPose ?gr ?p) (Grasped ?c ?g))
    :effect (and (HasCoffee ?c) (CanMove ?gr) (increase (total-cost) 1)))
  (:action pour
    :parameters (?gr ?p ?c ?g ?k ?p2 ?u)
    :precondition (and (CanPour ?gr ?p ?c ?g ?k ?p2 ?u) (AtPose ?gr ?p) (Grasped ?c ?g)
                       (AtPose ?k ?p2) (HasCream ?c))
    :effect (and (HasCream ?k) (CanMove ?gr) (not (HasCream ?c)) (increase (total-cost) 1)))
  (:action scoop
    :parameters (?gr ?p ?p2 ?s ?g ?k ?p3 ?u)
    :precondition (and (CanScoop ?gr ?p ?p2 ?s ?g ?k ?p3 ?u) (AtPose ?gr ?p) (Grasped ?s ?g)
                       (AtPose ?k ?p3) (HasSugar ?k))
    :effect (and (AtPose ?gr ?p2) (HasSugar ?s) (CanMove ?gr) (Scooped ?s)
                 (not (AtPose ?gr ?p)) (increase (total-cost) 1)))
  (:action dump
    :parameters (?gr ?p ?p3 ?s ?g ?k ?p2 ?u)
    :precondition (and (CanDump ?gr ?p ?p3 ?s ?g ?k ?p2 ?u) (AtPose ?gr ?p) (Grasped ?s ?g)
                       (AtPose ?k ?p2) (HasSugar ?s))
    :effect (and (HasSugar ?k) (CanMove ?gr) (not (HasSugar ?s)) (not (Scooped ?s))
                 (not (AtPose ?gr ?p)) (AtPose ?gr ?p3) (increase (total-cost) 1)))
  (:action stir
    :parameters (?gr ?p ?s ?g ?k ?p2 ?u)
    :precondition (and (CanStir ?gr ?p ?s ?g ?k ?p2 ?u) (AtPose ?gr ?p) (Grasped ?s ?g)
                       (AtPose ?k ?p2) (HasCoffee ?k) (HasCream ?k) (HasSugar ?k))
    :effect (and (Mixed ?k) (CanMove ?gr) (increase (total-cost) 1)))

  (:derived (Holding ?o)
    (exists (?g) (and (IsGrasp ?o ?g) (Grasped ?o ?g))))
  (:derived (On ?c ?b)
    (exists (?p ?p2) (and (BlockSupport ?c ?p ?b ?p2) (AtPose ?c ?p) (AtPose ?b ?p2)))))
