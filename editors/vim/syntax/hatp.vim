" Syntax highlighting for .hatp domains (the language of docs/language.md).
if exists("b:current_syntax")
  finish
endif

syntax case match

" Comments; `///` is a doc comment (shown on hover by `hatp lsp`).
syntax keyword hatpTodo TODO FIXME XXX NOTE contained
syntax match hatpComment "//.*$" contains=hatpTodo,@Spell
syntax match hatpDocComment "///.*$" contains=hatpTodo,@Spell
syntax region hatpComment start="/\*" end="\*/" contains=hatpTodo,@Spell

" Declarations start with one of these.
syntax keyword hatpDeclaration domain place type object enum agent attribute action task method trigger
syntax keyword hatpDeclaration communicate extern function problem sweep
" Clauses and statements inside declarations.
syntax keyword hatpClause pre done effect cost init belief agenda first vary of about by when
syntax keyword hatpConditional if else
syntax keyword hatpRepeat forall exists
syntax keyword hatpOperator and or not
syntax keyword hatpStorageClass controllable uncontrollable observable inferable hidden
syntax keyword hatpType bool int
syntax keyword hatpBoolean true false
syntax keyword hatpSelf self
" `at` and `position` are keywords only right after an observability word.
" (A lookbehind: a match starting at the keyword itself would lose to the keyword.)
syntax match hatpStorageClass "\%(\<\%(observable\|inferable\)\s\+\)\@<=\%(at\|position\)\>"
" `refutable` closes an observability clause, `weight` follows a method's name, and `goal` starts
" a problem's clause: all three stay ordinary names elsewhere (the language keeps them contextual).
syntax match hatpStorageClass "\<refutable\ze\s*;"
syntax match hatpClause "\%(\<method\s\+\h\w*\s\+\)\@<=weight\>"
syntax match hatpClause "^\s*\zsgoal\ze\s\+[^= \t]"
" After a top-level `cost`: `wait`, `idle` and `delay`.
syntax match hatpClause "\%(\<cost\s\+\)\@<=\%(wait\|idle\|delay\)\>"

" The name a declaration introduces.
syntax match hatpDeclaredName "\%(\<\%(domain\|type\|enum\|attribute\|action\|task\|method\|trigger\|function\|problem\|sweep\)\s\+\)\@<=\h\w*"

syntax match hatpNumber "\<\d\+\>"
syntax match hatpNumber "-\d\+\>"
syntax match hatpPunctuation "->\|==\|!=\|<=\|>=\|+=\|-=\|[=<>+*|-]"

highlight default link hatpTodo Todo
highlight default link hatpComment Comment
highlight default link hatpDocComment SpecialComment
highlight default link hatpDeclaration Keyword
highlight default link hatpClause Statement
highlight default link hatpConditional Conditional
highlight default link hatpRepeat Repeat
highlight default link hatpOperator Operator
highlight default link hatpStorageClass StorageClass
highlight default link hatpType Type
highlight default link hatpBoolean Boolean
highlight default link hatpSelf Constant
highlight default link hatpDeclaredName Function
highlight default link hatpNumber Number
highlight default link hatpPunctuation Operator

let b:current_syntax = "hatp"
