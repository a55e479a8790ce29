; Put a peg into an open drawer. Carrying is planned; stowing the peg in the drawer is learned,
; and ends where no one knows (the constant qhat), so the executor replans after it. Every name
; is this domain's own: task.yaml says which action is which classical role and which
; predicate is which fact of the initial state.
(define (domain peg_in_drawer)
  (:requirements :strips :typing :negative-preconditions)
  (:types thing pose grip config path policy)
  (:constants qhat - config stow-policy - policy)
  (:predicates
    ; certified by streams
    (PoseOf ?o - thing ?p - pose) (GripOf ?o - thing ?g - grip) (Config ?q - config) (Path ?t - path)
    (Reach ?q - config ?t - path ?o - thing ?g - grip ?p - pose)
    (Transit ?q1 - config ?t - path ?q2 - config)
    (Transfer ?q1 - config ?t - path ?q2 - config ?o - thing ?g - grip)
    (AboveDrawer ?o - thing ?g - grip ?q - config ?d - thing ?pd - pose ?pi - policy)
    (Landing ?o - thing ?d - thing ?pd - pose ?p - pose)
    ; static
    (Loose ?o - thing) (SetDown ?o - thing ?p - pose) (Receptacle ?d - thing)
    ; fluent
    (ArmAt ?q - config) (Free) (Idle) (Located ?o - thing ?p - pose) (Gripped ?o - thing ?g - grip)
    (Stowed ?o - thing ?d - thing ?pi - policy))

  (:action go
    :parameters (?q1 - config ?t - path ?q2 - config)
    :precondition (and (Transit ?q1 ?t ?q2) (ArmAt ?q1) (Free) (Idle))
    :effect (and (ArmAt ?q2) (not (ArmAt ?q1)) (not (Idle))))
  (:action carry
    :parameters (?q1 - config ?t - path ?q2 - config ?o - thing ?g - grip)
    :precondition (and (Transfer ?q1 ?t ?q2 ?o ?g) (ArmAt ?q1) (Gripped ?o ?g) (Idle))
    :effect (and (ArmAt ?q2) (not (ArmAt ?q1)) (not (Idle))))
  (:action take
    :parameters (?o - thing ?p - pose ?g - grip ?q - config ?t - path)
    :precondition (and (Reach ?q ?t ?o ?g ?p) (Located ?o ?p) (Free) (ArmAt ?q))
    :effect (and (Gripped ?o ?g) (Idle) (not (Located ?o ?p)) (not (Free))))
  (:action put-down
    :parameters (?o - thing ?p - pose ?g - grip ?q - config ?t - path)
    :precondition (and (Reach ?q ?t ?o ?g ?p) (SetDown ?o ?p) (Gripped ?o ?g) (ArmAt ?q))
    :effect (and (Located ?o ?p) (Free) (Idle) (not (Gripped ?o ?g))))
  ; learned: from a start above the drawer to the peg in it, let go
  (:action stow
    :parameters (?o - thing ?g - grip ?q1 - config ?d - thing ?pd - pose ?p - pose ?pi - policy)
    :precondition (and (AboveDrawer ?o ?g ?q1 ?d ?pd ?pi) (Landing ?o ?d ?pd ?p) (Receptacle ?d)
                       (Located ?d ?pd) (Gripped ?o ?g) (ArmAt ?q1))
    :effect (and (Stowed ?o ?d ?pi) (Located ?o ?p) (Free) (ArmAt qhat) (Idle)
                 (not (Gripped ?o ?g)) (not (ArmAt ?q1)))))
