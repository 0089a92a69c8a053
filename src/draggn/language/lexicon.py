"""The lexicon: how people say directions, counts, rooms, colours and objects.

This is the one home of those words. The synthetic corpus draws from the weighted banks
(``(word, weight)`` pairs); the readers of commands (segmenter, "not understood" gate,
spelling corrector, block descriptions) use the recognition tables at the end of this module,
which are derived from the same banks. A weight of 0 marks a word that is recognised but
never generated ("knapsack").

The choices follow what Mechanical Turk workers actually wrote for Cleanup World (words and
their rough frequencies, learned from the vocabulary of the real *train* split; no sentence
of the data is reproduced).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import TypeVar

from draggn.constants import Action, Color, Shape
from draggn.language.schema import MOVEMENT_ACTION, CallableUnit

Bank = tuple[tuple[str, float], ...]
K = TypeVar("K")

MOVE_VERBS: Bank = (
    ("go", 8.0),
    ("move", 5.0),
    ("", 4.0),
    ("walk", 1.0),
    ("head", 0.6),
    ("travel", 0.5),
    ("step", 0.4),
    ("proceed", 0.3),
    ("run", 0.2),
    ("slide", 0.2),
    ("advance", 0.2),
    ("go straight", 0.3),
    ("move yourself", 0.1),
    ("make your way", 0.1),
)


def _shades(*names: str) -> tuple[tuple[str, float], ...]:
    """Names of a shade of a colour ("crimson", "emerald"), read but never written into the
    corpus (weight 0): a word the model lacks is read as the colour's own word."""
    return tuple((name, 0.0) for name in names)


#: names of colours and rooms in Spanish, French, Italian and German, which people new to
#: English mix in ("go to la chambre rouge", "amarillo room go"): read as typed, never as
#: the spelling corrector's keywords (short as they are, "roo" and "blu" would be "rojo" and
#: "blau" before "room" and "blue")
FOREIGN_NAMES: frozenset[str] = frozenset(
    {"rojo", "roja", "rouge", "rosso", "rossa", "rot", "rote", "verde", "vert", "verte",
     "grün", "gruen", "grun", "azul", "bleu", "bleue", "blau", "amarillo", "amarilla",
     "jaune", "gelb", "giallo", "gialla", "chambre", "cuarto", "habitacion", "habitación",
     "zimmer", "stanza", "vermelho", "vermelha", "amarelo", "amarela",
     # Welsh (a colour's mutated form too: "ystafell goch") and Irish
     "ystafell", "coch", "goch", "gwyrdd", "wyrdd", "melyn", "felen", "seomra", "dearg",
     "gorm", "buí", "bui", "uaine"}
)  # fmt: skip


#: the other words of a command typed in another language (German, French, Spanish,
#: Italian, Portuguese, Dutch, and Hindi and Japanese as typed in Latin letters), by the
#: English a reader puts in their place ("" where English says nothing there): read only in
#: a command that is foreign by two of its words at least (:mod:`draggn.language.foreign`),
#: since some are English words too ("den", "pro", "mat")
FOREIGN_WORDS: dict[str, str] = {
    # going, bringing, putting, pushing
    **dict.fromkeys(
        ("geh", "gehe", "lauf", "va", "vas", "allez", "aller", "ve", "ir", "anda", "vaya",
         "vete", "vamos", "vai", "andare", "vada", "ga", "jao", "jaao", "jaiye", "chalo", "jana",
         "itte", "ike", "avanza", "avance", "avanzar", "avanti", "avancez"),
        "go",
    ),
    **dict.fromkeys(
        ("bring", "bringe", "bringen", "porte", "apporte", "amène", "amene", "trae", "porta",
         "traga", "breng"),
        "bring",
    ),
    **dict.fromkeys(("lleva", "llevate", "llévate", "leva", "leve"), "take"),
    **dict.fromkeys(("camina", "camine", "cammina", "marche", "marchez", "caminha"), "walk"),
    **dict.fromkeys(("termina", "termine", "finisci"), "finish"),
    **dict.fromkeys(("mueve", "mueva", "sposta"), "move"),
    **dict.fromkeys(
        ("stell", "stelle", "mets", "mettez", "pose", "pon", "ponga", "coloca", "metti",
         "coloque", "zet", "rakho"),
        "put",
    ),
    **dict.fromkeys(("schieb", "schiebe", "pousse", "empuja", "spingi", "empurra", "duw"), "push"),
    # the little words
    **dict.fromkeys(
        ("den", "die", "das", "dem", "der", "le", "les", "la", "el", "los", "las", "il", "lo",
         "de", "het"),
        "the",
    ),
    **dict.fromkeys(("ins", "dans", "nella", "nel", "nello"), "into the"),
    **dict.fromkeys(("en", "dentro"), "in"),
    **dict.fromkeys(("zum", "zur", "au", "aux", "al", "alla", "ao", "pro", "pra"), "to the"),
    **dict.fromkeys(("naar", "vers", "para", "à"), "to"),
    **dict.fromkeys(("und", "et", "y", "e"), "and"),
    **dict.fromkeys(
        ("dann", "puis", "ensuite", "luego", "después", "despues", "poi", "depois"), "then"
    ),
    **dict.fromkeys(("primero", "primera", "primeiro", "zuerst", "eerst"), "first"),
    **dict.fromkeys(("lekin", "aber", "mais", "pero", "maar"), "but"),
    **dict.fromkeys(("nicht", "no"), "not"),
    **dict.fromkeys(
        ("bitte", "favor", "favore", "por", "per", "alsjeblieft", "kripya", "kudasai", "vous",
         "plaît", "plait", "s'il", "san", "nach", "a", "mein", "ni", "ko", "bhi", "ándale",
         "andale", "órale"),
        "",
    ),
    # rooms, colours, blocks
    **dict.fromkeys(
        ("raum", "salle", "pièce", "piece", "sala", "quarto", "kamer", "kamra", "kamre", "heya"),
        "room",
    ),
    **dict.fromkeys(
        ("roten", "roter", "rotes", "roja", "rossa", "vermelho", "vermelha", "rode", "rood",
         "laal", "lal", "aka", "akai"),
        "red",
    ),
    **dict.fromkeys(
        ("grünen", "grüne", "grüner", "gruenen", "verdi", "groene", "groen", "hara", "hare",
         "midori"),
        "green",
    ),
    **dict.fromkeys(("blauen", "blaue", "blauer", "blauwe", "blauw", "neela", "nila", "ao", "aoi"),
                    "blue"),
    **dict.fromkeys(
        ("gelben", "gelbe", "gelber", "amarelo", "amarela", "gele", "geel", "peela", "pila",
         "kiiro", "kiiroi"),
        "yellow",
    ),
    **dict.fromkeys(("stuhl", "chaise", "silla", "sedia", "cadeira", "stoel", "kursi"), "chair"),
    **dict.fromkeys(("korb", "panier", "canasta", "cesta", "cestino", "cesto", "mand", "tokri"),
                    "basket"),
    **dict.fromkeys(("tasche", "sac", "bolsa", "borsa", "tas"), "bag"),
    **dict.fromkeys(("mochila", "zaino", "rugzak"), "backpack"),
    # steps and ways
    **dict.fromkeys(("schritte", "pasos", "passi", "passos", "stappen"), "steps"),
    **dict.fromkeys(("schritt", "paso", "passo", "stap"), "step"),
    **dict.fromkeys(("links", "gauche", "izquierda", "sinistra", "esquerda"), "left"),
    **dict.fromkeys(("rechts", "droite", "derecha", "destra", "direita"), "right"),
    **dict.fromkeys(("norden", "nord", "norte", "noord"), "north"),
    **dict.fromkeys(("süden", "sueden", "sud", "sur", "sul", "zuid"), "south"),
    **dict.fromkeys(("osten", "oost", "leste"), "east"),
    **dict.fromkeys(("westen", "ouest", "oeste", "ovest"), "west"),
    **dict.fromkeys(("ein", "eine", "einen", "uno", "una", "un", "une", "een"), "1"),
    **dict.fromkeys(("zwei", "deux", "dos", "due", "dois", "twee"), "2"),
    **dict.fromkeys(("drei", "trois", "tres", "tre", "três", "drie"), "3"),
    # Tagalog, as Filipinos mix it with English ("punta ka sa red room", "dalhin mo yung
    # chair sa blue room", "south ka muna 4 steps tapos west 2")
    **dict.fromkeys(("punta", "pumunta", "tara"), "go"),
    **dict.fromkeys(("dalhin", "dalahin"), "bring"),
    **dict.fromkeys(("ilagay", "lagay"), "put"),
    "balik": "go back", "bumalik": "go back", "papasok": "enter", "pumasok": "enter",
    "dadaan": "go through", "dumaan": "go through", "tapos": "then", "pagkatapos": "then",
    "wag": "don't", "huwag": "don't", "yung": "the", "ang": "the", "sa": "to", "dito": "here",
    "isa": "1", "dalawa": "2", "tatlo": "3",
    # Swahili and Sheng, as Kenyans mix them with English ("enda red room lakini usiingie
    # green room", "sukuma ile chair mpaka blue room", "songa west mara mbili")
    "enda": "go", "uende": "go", "nenda": "go", "songa": "move", "sukuma": "push",
    "peleka": "take", "pitia": "go through", "mpaka": "to", "hadi": "to", "kwanza": "first",
    "alafu": "then", "halafu": "then", "kisha": "then", "lakini": "but", "usiingie": "don't enter",
    "usiende": "don't go to", "moja": "1", "mbili": "2", "tatu": "3", "nne": "4", "tano": "5",
    "hiyo": "the", "ile": "the", "hii": "the", "toka": "leave", "hapo": "", "sasa": "",
    "msee": "", "buda": "", "niaje": "", "poa": "", "fiti": "", "haraka": "", "tafadhali": "",
    "unajua": "", "si": "",
    # Welsh and Irish, as their speakers mix a word or two into English ("go to the coch
    # room", "ó dheas twice and then siar once"); not Welsh "de" (south, and others' "of") nor
    # "glas" (Welsh blue, Irish green)
    "ystafell": "room", "coch": "red", "goch": "red", "gwyrdd": "green", "wyrdd": "green",
    "melyn": "yellow", "felen": "yellow", "cadair": "chair", "gadair": "chair",
    "basged": "basket", "fasged": "basket", "gogledd": "north", "dwyrain": "east",
    "gorllewin": "west", "nôl": "fetch", "diolch": "", "fawr": "", "plis": "",
    "seomra": "room", "dearg": "red", "gorm": "blue", "buí": "yellow", "bui": "yellow",
    "uaine": "green", "cathaoir": "chair", "ciseán": "basket", "cisean": "basket",
    "mála": "bag", "suas": "up", "síos": "down", "sios": "down", "thuaidh": "north",
    "dheas": "south", "soir": "east", "siar": "west", "ó": "", "thoil": "", "raibh": "",
    "maith": "", "agat": "",
    # Quebec French as franglais mixes it ("bouge deux fois vers le sud pis une fois à
    # l'ouest", "go dans le yellow room pis attends-moi là"), and a Swede's "nej, vänta"
    "bouge": "move", "bougez": "move", "fois": "times", "pis": "then", "attends": "wait",
    "attendez": "wait", "moi": "me", "là": "there", "merci": "", "euh": "", "fais": "take",
    "faites": "take", "non": "no", "oublie": "forget", "oubliez": "forget", "l'est": "the east",
    "l'ouest": "the west", "nej": "no", "vänta": "wait", "nei": "no",
    # Brazilian Portuguese ("leva a chair pro green room e volta aqui", "vai no yellow room mas
    # não entra no red": its "no" is "in the" there, see foreign._PORTUGUESE_NO) and more
    # Hinglish ("do baar south jao", "blue backpack ko yahan le aao")
    "não": "not", "nao": "not", "entra": "enter", "fica": "stay", "lá": "there", "aqui": "here",
    "volta": "come back", "beleza": "", "tá": "", "pfv": "", "mas": "but", "aur": "and",
    "yahan": "here", "wahan": "there", "wapas": "back", "baar": "times", "arre": "", "bas": "",
    # Spanish numbers and times, as Spanglish mixes them ("camina south cuatro veces")
    "cuatro": "4", "cinco": "5", "seis": "6", "veces": "times", "vez": "time", "porfa": "",
    "oye": "",
    # Hindi as typed in Latin letters ("ek step upar jao", "teen steps south chalo , phir ek
    # step east"); its phrases of several words are read first (:mod:`draggn.language.foreign`)
    "phir": "then", "pehle": "first", "ek": "1", "teen": "3", "upar": "up", "neeche": "down",
    "niche": "down", "daaye": "right", "daayen": "right", "baaye": "left", "baayen": "left",
    "jaake": "go", "daal": "put", "daalo": "put", "woh": "that", "ghusna": "enter",
    "ghuso": "enter",
    # Indonesian and Malay ("tolong bawa chair ke yellow room", "ambil backpack , bawa ke
    # sini ya") and Swahili ("nenda chumba cha red sasa hivi")
    "bawa": "bring", "ambil": "take", "pergi": "go", "masuk": "enter", "ke": "to",
    "sini": "here", "sana": "there", "ruang": "room", "kamar": "room", "lalu": "then",
    "kembali": "come back", "jangan": "don't", "chumba": "room", "lete": "bring",
    "rudi": "come back",
    **dict.fromkeys(("tolong", "dong", "sekarang", "hivi", "cha"), ""),
    # Vietnamese, as learners mix it with English ("đi đến the green room", "robot go to room
    # màu vàng": the room of yellow colour, "đi một step to east")
    "đi": "go", "đến": "to", "tới": "to", "vào": "into", "phòng": "room", "vàng": "yellow",
    "đỏ": "red", "lên": "up", "xuống": "down", "trái": "left", "phải": "right",
    "bước": "step", "mang": "bring", "đẩy": "push", "một": "1", "hai": "2",
    **dict.fromkeys(("màu", "nhé", "ạ", "ơn", "làm", "vui", "lòng"), ""),
    **dict.fromkeys(
        ("ka", "kang", "mo", "po", "naman", "lang", "na", "ha", "muna", "paki", "nga", "taas",
         "bilisan", "yun", "bilkul", "yaar", "bhai", "kar", "karo", "se"),
        "",
    ),
}  # fmt: skip
#: the words of older English (Shakespeare's, a pirate's in a film) by today's ("" for a word
#: that only calls out): no word of today's English is spelled as one of them, so they are
#: read so wherever they stand (:func:`draggn.language.foreign.in_english`)
OLDER_ENGLISH: dict[str, str] = {
    "thou": "you", "thee": "you", "ye": "you", "thy": "your", "thine": "your",
    "thyself": "yourself", "shalt": "shall", "dost": "do", "doth": "does", "hath": "has",
    "prithee": "please", "hie": "go", "betake": "go", "hither": "here", "thither": "there",
    "whither": "where", "yon": "that", "yonder": "", "ere": "before", "wherefore": "why",
    "anon": "soon", "morrow": "tomorrow", "matey": "mate", "hark": "", "avast": "",
    "ahoy": "", "forsooth": "", "verily": "", "arr": "", "arrr": "", "twain": "two",
    "lieth": "is", "liest": "is", "standeth": "is", "goest": "go", "beseech": "ask",
}  # fmt: skip

#: the words of regional English (Scots, the American South, Singapore, London) by the
#: standard's, "" for a word that only colours the voice ("och", "y'all", "lah"): spellings
#: of speech with one meaning each, read so wherever they stand
REGIONAL_ENGLISH: dict[str, str] = {
    "tae": "to", "intae": "into", "doon": "down", "oot": "out", "awa": "go", "yer": "your",
    "oughta": "ought to", "gotta": "got to", "gonna": "going to", "wanna": "want to",
    "och": "", "y'all": "", "yall": "", "darlin": "", "lah": "", "leh": "", "lor": "",
    "innit": "", "bruv": "", "guv": "", "wi": "with", "yersel": "yourself",
    "bide": "stay", "hor": "", "meh": "", "sia": "", "liao": "", "oya": "",
    # Scots and Geordie
    "dinnae": "don't", "dinna": "don't", "mak": "make", "gan": "go", "wee": "", "haud": "hold",
    "hoachin": "", "fower": "four", "guid": "good", "gie": "give",
    # Jamaican English
    "inna": "into", "di": "the", "nuh": "don't", "badda": "", "jus": "just", "tru": "through",
    "fus": "first", "mek": "", "yuh": "", "shub": "push",
    # Trinidadian English (and see REGIONAL_IN_COMPANY)
    "doh": "don't", "allyuh": "",
    # London's (and a child's) spelling of speech
    "norf": "north", "souf": "south",
    # Yorkshire's ("tek t' basket int' green room then get thissen back 'ere"), Newfoundland's
    # call ("b'y"), South Africa's sigh ("eish")
    "tek": "take", "thissen": "yourself", "yersen": "yourself", "missen": "myself",
    "b'y": "", "eish": "",
    # more Scots ("twa steps east , then twa sooth", "gonnae fetch the wee basket")
    "sooth": "south", "twa": "two", "gonnae": "",
    # Nigerian Pidgin ("abeg waka go yellow room", "the room wey get green bag"), Singlish's
    # "can anot" (can or not), the American South's "fer"
    "abeg": "please", "oga": "", "wetin": "what", "wey": "that", "anot": "or not",
    "fer": "for",
}  # fmt: skip

#: words typed with the sound speech drops marked by an apostrophe at their edge ("'ere",
#: "t'", "int'"), which the normaliser would part from the word and leave as another word
#: ("ere" is older English's "before", "int" no word at all); read before it does
ELIDED_WORDS: dict[str, str] = {
    "'ere": "here", "'em": "them", "'ome": "home", "'ead": "head", "'ave": "have",
    "'alf": "half", "'ang": "hang", "t'": "the", "int'": "into the", "an'": "and",
    "o'": "of", "wi'": "with", "fro'": "from", "ov'": "of",
}  # fmt: skip


#: regional words that are other languages' words too ("de": German's and Dutch's "the"),
#: read as the standard's only beside a word of :data:`REGIONAL_ENGLISH` ("wha yuh waiting
#: for ? move de block by de green room")
REGIONAL_IN_COMPANY: dict[str, str] = {"de": "the", "dem": "them"}


def _foreign(*names: str) -> tuple[tuple[str, float], ...]:
    """Other languages' names of a colour or a room (:data:`FOREIGN_NAMES`), weight 0."""
    assert FOREIGN_NAMES.issuperset(names)
    return _shades(*names)


#: direction words per movement unit; compass words are as common as relative ones
DIRECTION_WORDS: dict[CallableUnit, Bank] = {
    CallableUnit.GO_UP: (
        ("up", 6.0),
        ("north", 3.0),
        ("upward", 0.3),
        ("upwards", 0.3),
        ("northward", 0.1),
        *_shades("northwards", "northerly", "skyward", "skywards", "northbound", "upstairs"),
    ),
    CallableUnit.GO_DOWN: (
        ("down", 6.0),
        ("south", 3.0),
        ("downward", 0.3),
        ("downwards", 0.3),
        ("southward", 0.1),
        *_shades("southwards", "southerly", "southbound", "downstairs"),
    ),
    CallableUnit.GO_LEFT: (
        ("left", 6.0),
        ("west", 3.0),
        ("westward", 0.1),
        *_shades("westwards", "westerly", "leftward", "leftwards", "westbound"),
    ),
    CallableUnit.GO_RIGHT: (
        ("right", 6.0),
        ("east", 3.0),
        ("eastward", 0.1),
        *_shades("eastwards", "easterly", "rightward", "rightwards", "eastbound"),
    ),
}

#: phrases that name a direction with a preposition ("to the left", "towards the north")
DIRECTION_PHRASES: dict[CallableUnit, tuple[str, ...]] = {
    CallableUnit.GO_UP: ("to the north", "towards the north", "up the grid", "to the top"),
    CallableUnit.GO_DOWN: ("to the south", "towards the south", "to the bottom", "downwards"),
    CallableUnit.GO_LEFT: ("to the left", "to your left", "to the west", "towards the west"),
    CallableUnit.GO_RIGHT: ("to the right", "to your right", "to the east", "towards the east"),
}

STEP_NOUNS: Bank = (
    ("steps", 5.0),
    ("times", 4.0),
    ("spaces", 3.0),
    ("space", 0.5),
    ("moves", 0.6),
    ("units", 0.5),
    ("paces", 0.4),
    ("squares", 0.4),
    ("spots", 0.3),
    ("cells", 0.2),
    ("tiles", 0.2),
    ("blocks", 0.1),
)
SINGULAR_NOUN: dict[str, str] = {
    "steps": "step",
    "times": "time",
    "spaces": "space",
    "space": "space",
    "moves": "move",
    "units": "unit",
    "paces": "pace",
    "squares": "square",
    "spots": "spot",
    "cells": "cell",
    "tiles": "tile",
    "blocks": "block",
}

NUMBER_NAMES: tuple[str, ...] = (
    "zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
)  # fmt: skip
MULTIPLIERS: dict[int, tuple[str, ...]] = {1: ("once",), 2: ("twice",), 3: ("thrice",)}
#: words a speech recogniser (or a hurried typist) writes for a number, read as that number
#: only right before a noun that counts steps ("take for steps down", "too steps left")
NUMBER_SOUND_ALIKES: dict[str, str] = {
    "for": "four", "fore": "four", "to": "two", "too": "two", "tu": "two", "won": "one",
    "tree": "three", "free": "three", "ate": "eight",
}  # fmt: skip
#: what comes before the "n't" of a negation ("is" of "isn't", "ca" of "can't", "wo" of
#: "won't"): the normaliser joins "isn t" into "isn't", the segmenter knows "isnt" too
NEGATION_STEMS: tuple[str, ...] = (
    "is", "are", "was", "were", "do", "does", "did", "has", "have", "had", "ca", "wo",
    "should", "could", "would", "must",
)  # fmt: skip

#: words that join the segments of a compound command, and open a segment cut out of one
CONNECTORS: Bank = (
    ("then", 5.0),
    (", then", 4.0),
    ("and", 3.0),
    ("and then", 3.0),
    (",", 3.0),
    (", and then", 1.0),
    (", and", 1.0),
    (". then", 0.5),
    (".", 0.5),
    ("after that", 0.4),
    ("next", 0.3),
    ("now", 0.3),
    ("then you", 0.2),
    ("and also", 0.1),
    ("followed by", 0.1),
)
LAST_CONNECTORS: Bank = (
    ("finally", 1.0),
    ("lastly", 0.6),
    ("and finally", 0.6),
    (", finally", 0.4),
)

OPENERS: Bank = (
    ("", 40.0),
    ("please", 1.0),
    ("now", 0.6),
    ("robot ,", 0.3),
    ("i want you to", 0.3),
    ("can you", 0.3),
    ("first", 0.4),
    ("first ,", 0.2),
    ("ok", 0.1),
)
CLOSERS: Bank = (
    ("", 40.0),
    ("please", 0.6),
    ("again", 0.3),
    ("more", 0.2),
    ("and stop", 0.4),
    ("and wait", 0.1),
    ("and face the wall", 0.1),
    ("now", 0.2),
)

#: the sounds people type while they think ("go to the, um, the green room"): dropped with
#: the commas around them, they leave what was meant ("go to the , the green room" is then
#: read as "go to the green room")
HESITATIONS: frozenset[str] = frozenset(
    {"um", "umm", "uhm", "uh", "uhh", "er", "erm", "ehm", "hmm", "hmmm"}
)
#: words that only say how the speaker feels ("ugh, fine, green room", "sigh... one step
#: up", "wow"): dropped with the pause after them, like a hesitation
#: laughter typed in a chat, which ends what was said before it as a full stop does ("im on
#: my lunch break lol just go to red room")
LAUGHTER: frozenset[str] = frozenset(
    {"lol", "lool", "lolol", "lmao", "lmfao", "rofl", "haha", "hahaha", "hehe", "heh", "xd"}
)
INTERJECTIONS: frozenset[str] = frozenset(
    {"ugh", "ughh", "sigh", "whatever", "wow", "omg", "geez", "jeez", "meh", "argh", "gah",
     "bruh", "smh", "welp", "yikes", "oof", "ffs", "duh", "pfft", "tsk", "ahem", "yay",
     "righto", "rightio", "righty", "ah", "ahh", "aah"}
)  # fmt: skip
#: words people wrap a command in that ask for nothing: politeness, hedges, discourse markers,
#: haste and addressing the robot ("um, could you kindly go to the red room asap, thanks").
#: A model that does not know one drops it like any unknown word (and says so), but it is not
#: a sign that the command is something else: the "most words unknown" gate does not count
#: it. Words that could carry a request's content ("move", "room", "not") are never here.
FILLER_WORDS: frozenset[str] = frozenset(
    {
        "please", "pls", "plz", "plse", "kindly", "thanks", "thank", "thx", "ty", "cheers",
        "could", "would", "can", "will", "you", "u", "ya", "mind", "need", "needs", "want",
        "wanna", "gonna", "gotta", "like", "maybe", "perhaps", "just", "actually", "really",
        "basically", "kinda", "sorta", "so", "well", "ok", "okay", "alright", "hey", "hi",
        "hello", "yo", "oh", "now",
        "asap", "quickly", "quick", "fast", "immediately", "soon", "bot", "robot", "buddy",
        "bestie", "bro", "brah", "dude", "pal", "mate", "friend", "dear", "sir", "i", "me",
        "i'd", "id", "i'm", "im",
        "bother", "yeah", "wish", "ideally", "hopefully", "fine", "happy", "seriously",
        "might", "probably", "guess", "suppose", "reckon", "believe", "wrong",
        "anyway", "anyways", "anyhow", "tiny", "teeny", "teensy", "sweetie", "sweetheart",
        "sweetpea", "kiddo",
        # how an older user addresses the robot ("east twice please young man")
        "young", "man", "lady", "madam", "ma'am", "maam", "sonny", "lad", "laddie", "dearie",
        "darling", "honey", "hun",
    }
    | HESITATIONS
    | INTERJECTIONS
    | LAUGHTER
)  # fmt: skip

#: shorthand people type, and what it stands for: read before punctuation is ("w/o" is one
#: word, not "w" and "o")
ABBREVIATIONS: dict[str, str] = {
    "w/o": "without", "w/": "with", "rm": "room", "rms": "rooms", "n": "and", "grn": "green",
    "mv": "move", "gr8": "great", "da": "the", "rum": "room",
    "yel": "yellow", "ylw": "yellow", "pls": "please", "plz": "please", "ur": "your",
    "al": "to the", "la": "the", "el": "the", "le": "the",
    # ordinals in figures, once list marks ("1st : north") are read: "the 2nd closest block",
    # "on 2nd thought" (else "2nd" is a count and an unknown "nd")
    "1st": "first", "2nd": "second", "3rd": "third", "4th": "fourth", "5th": "fifth",
    "6th": "sixth",
    # contractions typed without their apostrophe, which are no other word
    "dnt": "don't", "thats": "that's", "theres": "there's", "youre": "you're", "whats": "what's",
    "wats": "what's", "wots": "what's", "wuts": "what's",
    # a stenographer's clipped words ("BSKT → GRN RM. RBT RTN BLU.", "CHR TO MAG RM.")
    "rtn": "return", "blu": "blue", "mag": "magenta",
    "wheres": "where's", "heres": "here's", "isnt": "isn't", "arent": "aren't",
    "outta": "out of", "outa": "out of", "u": "you", "nav": "go",
    # a learner's name of the backpack, which splits into a way and a bag ("back bag")
    "backbag": "backpack", "bagpack": "backpack",
    # texted words the spelling corrector cannot reach, not being letters alone
    "b4": "before",
    # a programmer's attribute names: "<move obj='chair' dest='blue'/>"
    "obj": "the", "dest": "to",
    "nope": "no",
}  # fmt: skip
#: words typed as texters type them that the models know as typed (their corpus has such
#: slips), read in a user's command as what they stand for ("go grn thn rd")
TEXTED: dict[str, str] = {"thn": "then", "goto": "go to", "thru": "through"}
#: words that name a room by how it relates to others or to the run, not by what it is
#: called ("the current room", "the previous room", "the other room"): a model may read
#: them, or the references resolve them; they are no room the world lacks
RELATIONAL_ROOM_WORDS: frozenset[str] = frozenset(
    {
        "current", "previous", "other", "next", "last", "first", "second", "third", "same",
        "original", "starting", "start", "initial", "final", "adjacent", "neighbouring",
        "neighboring", "nearest", "closest", "nearby", "opposite", "new", "old", "former",
        "prior", "present", "destination", "target", "goal", "correct", "right", "wrong",
    }
)  # fmt: skip
#: words that place a room beside another, by the side of the other it lies on ("the room
#: to the left of this one", "the room below the red room", "the room east of here")
BESIDE_WORDS: dict[str, str] = {
    **dict.fromkeys(("left", "west"), "left"),
    **dict.fromkeys(("right", "east"), "right"),
    **dict.fromkeys(("above", "over", "north", "up"), "top"),
    **dict.fromkeys(("below", "under", "beneath", "underneath", "south", "down"), "bottom"),
}
#: common words a keyword is one letter from, which people mean as typed: "once you're
#: *done* there" is no "one", "you can *rest* in the green room" no "west", "and then *halt*"
#: no "hall", Jamaican "*den* one step south" (then) no "down"
NEVER_SLIPS: frozenset[str] = frozenset(
    {"done", "rest", "resting", "gone", "none", "lone", "lift", "lifts", "forth", "hand",
     "sake", "hero", "hover", "clock", "clocks", "halt", "halts", "den", "bypass", "bypassing",
     # a programmer's names of what goes where ("src" is no "sec")
     "src", "tgt",
     # "don't you dare go into green" is a saying that forbids (no "are")
     "dare"}
)  # fmt: skip
#: the words a question opens with ("why is the chair yellow", "what's the room under
#: you?"); "what's" and the like are these with "'s"
QUESTION_WORDS: frozenset[str] = frozenset({"what", "which", "who", "whose", "why", "how", "where"})
#: words that make the next word a noun: "take *the* basket", "a hop" (no verb of going)
DETERMINERS: frozenset[str] = frozenset({"the", "a", "an", "that", "this", "my", "your"})
#: pronouns for blocks and people: never a slip of another word ("put *them* in the blue
#: room" is not "put the in ...")
PRONOUNS: frozenset[str] = frozenset(
    {"it", "them", "they", "those", "these", "both", "all", "itself", "themselves"}
)
#: verbs of going the models may not know ("mosey down to the red room", "pop into the
#: yellow room"): where one is not a noun (after "the", "a"), it is read as "go"
GOING_VERBS: frozenset[str] = frozenset(
    {
        "scoot", "hop", "pop", "wander", "mosey", "stroll", "saunter", "amble", "dash", "run",
        "hurry", "zip", "rush", "jog", "trot", "scurry", "drive", "travel", "proceed",
        "venture", "glide", "sprint", "race", "hustle", "nip", "dart", "zoom", "shuffle",
        "march", "stride", "meander", "cruise", "skedaddle", "scamper", "tiptoe", "sneak",
        "creep", "roam", "trek", "journey", "pootle", "toddle", "waddle", "bolt", "scuttle",
        "hike", "navigate", "relocate", "advance", "went", "gone", "goes", "walked", "finish",
        "hit", "tp", "teleport", "warp", "popping", "scooting", "hopping", "zipping",
        "taxi", "land", "tour", "downclimb", "abseil", "rappel",
        "nipping", "dashing", "strolling", "wandering", "heads", "shred", "paddle", "skate",
        "surf", "bounce", "sink", "drift", "flow", "bear", "waka", "git",
    }
)  # fmt: skip
#: the verbs a movement or an errand opens with most often, which every reader of movements
#: knows ("go west 2", "take 1 step north")
MOVEMENT_VERBS: frozenset[str] = frozenset({"go", "move", "walk", "step", "head", "run", "take"})
#: verbs of moving a block the models may not know ("convey the basket to ...", "wheel the
#: backpack over to ..."): read as "take" where the verb is not known (so is a verb of going
#: before a block: "relocate the basket")
MOVING_VERBS: frozenset[str] = frozenset(
    {
        "convey", "transport", "deposit", "wheel", "haul", "lug", "ferry", "cart", "shift",
        "transfer", "tow", "roll", "nudge", "shunt", "heave", "fetch", "evacuate",
        "stick", "plonk", "bung", "yoink", "stash",
    }
)  # fmt: skip
#: colours as screens code them (red, green, blue from 0 to 255), by the word for each:
#: "#00ff00" and "rgb(0, 0, 255)" are read as the word of the code nearest, and that word as
#: any other ("orange" is a shade of red, "cyan" no colour of Cleanup World)
COLOR_CODES: dict[str, tuple[tuple[int, int, int], ...]] = {
    "red": ((255, 0, 0),), "green": ((0, 255, 0), (0, 128, 0)), "blue": ((0, 0, 255),),
    "yellow": ((255, 255, 0),), "magenta": ((255, 0, 255),), "purple": ((128, 0, 128),),
    "orange": ((255, 165, 0),), "pink": ((255, 192, 203),), "cyan": ((0, 255, 255),),
    "black": ((0, 0, 0),), "white": ((255, 255, 255),), "grey": ((128, 128, 128),),
    "brown": ((150, 75, 0),),
}  # fmt: skip
#: colour words of no Cleanup World colour: a room called by one is a room the world lacks
#: ("the black room"), never a slip of a keyword ("black" is not "back")
OTHER_COLOR_WORDS: frozenset[str] = frozenset(
    {
        "black", "white", "brown", "grey", "gray", "silver", "beige", "cyan", "teal",
        "turquoise", "lavender", "tan", "cream", "ivory", "indigo", "khaki",
    }
)  # fmt: skip
#: verbs whose "up" makes a verb of going ("end up in the green room"), read as "go" with it
GOING_UP_VERBS: frozenset[str] = frozenset(
    {"end", "ends", "ended", "wind", "winds", "wound", "finish", "hurry", "speed", "hop"}
)
#: a request said in jest, taken back: "go to red ... jk", "go left , no , just kidding , right"
JOKED: tuple[str, ...] = (
    "just kidding",
    "kidding",
    "only kidding",
    "just joking",
    "only joking",
    "jk",
    "j/k",
)
#: marks that take back all that was said before them: "go to the red room , scratch that"
#: asks for nothing; "... , never mind , go to the green room" for what follows
TAKE_ALL_BACK: tuple[str, ...] = (
    "scratch that", "forget that", "forget it", "forget all that", "never mind", "nevermind",
    "nvm", "cancel that", "cancel", "scrap that", "strike that", "belay that",
    "disregard that", "ignore that", "undo that", "abort",
    "forget i said anything", "forget i said that", "forget what i said", "forget i asked",
    # a radio operator's ("proceed yellow room ... negative , cancel that instruction")
    "cancel that instruction", "cancel that order", "cancel that command",
    "cancel that request", "disregard that instruction", "disregard that order",
    "ignore that instruction", "cancel last instruction", "cancel my last instruction",
    # "leave it" after a mark: the errand with the block is off ("..., no, hang on, leave
    # it, just go to the green room yourself"); alone it may be "and leave it there"
    "hang on leave it", "hold on leave it", "wait leave it", "no wait leave it", "no leave it",
    "actually leave it", "nah leave it",
)  # fmt: skip
#: marks that take back what was said before them where nothing follows ("go to the red
#: room , actually no"); with more after, what they take back depends on what follows
TAKEN_BACK_AT_THE_END: tuple[str, ...] = (
    *TAKE_ALL_BACK, "actually no", "actually don't", "no wait", "wait no", "no no",
    "on second thought", "on second thoughts", "no",
    # ("..., wait, no, don't do anything")
    "don't do anything", "do nothing", "don't do that", "don't do it", "don't bother",
    # ("go to red , don't", "go to red ... jk")
    "don't", "do not", *JOKED,
)  # fmt: skip
#: the words that take back what was just said ("go to the red, no wait, the green room"),
#: read with or without commas between them ("no , wait")
SELF_CORRECTIONS: tuple[str, ...] = (
    "sorry i meant", "sorry i mean", "i meant", "i mean", "no sorry", "sorry", "wait actually",
    "actually wait",
    "actually", "or rather", "no", "oops", "whoops", "my bad", "make that", "no make it",
    "no wait", "i meant to say", "wait no", "no i said", "oh wait", "no no", "on second thought",
    "on second thoughts", "change of plan", "change of plans", "other way round",
    "the other way round", "other way around", "the other way around", *JOKED,
    # a polite writer's ("actually , no , i beg your pardon , i meant the green room")
    "i beg your pardon", "beg your pardon", "pardon me", "i do apologise", "i apologise",
    "my apologies",
    *TAKE_ALL_BACK,
)  # fmt: skip
#: thanks, which end or follow a request and ask for nothing: dropped with the "and" or
#: comma that joins them ("red room, please & thank you" is "red room, please")
COURTESIES: tuple[str, ...] = (
    "thank you very much", "thank you so much", "thanks a lot", "thanks so much",
    "thank you", "thank u", "thanks", "thx", "ty", "cheers",
    "i'd appreciate it", "i would appreciate it", "i'd appreciate that", "much appreciated",
    "when you get a chance", "when you get the chance", "when you have a moment",
    "when you get a sec", "when you get a second", "when you have a sec",
    "when you have a second", "when you get a minute", "when you have a minute",
    "when you can", "if you can", "if you could", "if possible", "if you don't mind",
    # ... and in the words of other languages, which learners of English keep
    "por favor", "per favore", "s'il vous plaît", "s'il vous plait", "bitte", "onegai",
    "onegaishimasu", "kudasai", "obrigado", "obrigada", "gracias", "merci", "grazie", "danke",
    "i am coming", "i'm coming", "i am on my way", "i'm on my way",
    "if that's ok", "if that's okay", "that's all i ask", "that is all", "that's all",
    "if it is not too much trouble", "if it's not too much trouble",
    "if it would not be too much trouble", "if it wouldn't be too much trouble",
    "if it is no bother", "if it's no bother", "at your earliest convenience",
    "many thanks in advance", "thanks in advance", "thank you in advance", "many thanks",
    "good morning", "good afternoon", "good evening",
    "if it isn't too much trouble", "if it's no trouble", "if you would",
    "only if it's no trouble", "only if it's not too much trouble", "only if you can",
    "only if you have time", "sorry only if it's no trouble",
    "no rush", "no hurry", "no pressure", "no worries", "take your time", "just in case",
    "final answer", "that's my final answer", "do you know what", "you know what",
    "and nothing more", "and nothing else", "nothing more", "that's it",
    "then we're all done", "then we're done", "and we're done", "then you're all done",
    "all done",
    "ok", "okay", "great", "got it",
    "don't mess it up", "don't mess this up", "don't screw it up",  # (with "and" as well)
    "then you're off the clock", "you're off the clock",

    "when i get back", "when i'm back", "when i come back", "when i return",
    "by the time i'm back", "by the time i get back", "by the time i come back",
    "before i get back", "before i'm back", "i'm begging you", "i beg you", "i'm begging",
    "i swear", "come on", "for real", "for the love of god",
    "i might be wrong , but", "i might be wrong but", "i could be wrong , but",
    "i could be wrong but", "i may be wrong , but", "i may be wrong but",
    "correct me if i'm wrong , but", "correct me if i'm wrong but",
    "how's it going", "hows it going", "how are you", "how are you doing", "what's up",
    "hope you're well", "hope you are well", "hope you're doing well",
    # a radio's sign-offs and an Irish speaker's "grand": they end a request
    "copy", "copy that", "roger", "roger that", "over and out", "grand", "sound",
    # and the names a Southerner or a Northerner calls one by
    "sugar", "hon", "honey", "darling", "darlin'", "our kid", "y'hear", "ya hear",
    "not a step more", "not a step more now", "and not a step more",
)  # fmt: skip
#: how the robot is to do it alone, which it always does: dropped like a courtesy ("go on
#: your own to the red room", "..., all by yourself")
MANNERS: tuple[str, ...] = (
    "all on your own",
    "on your own",
    "all by yourself",
    "by yourself",
    "by itself",
    "without any help",
    "without help",
    "unaided",
    "unassisted",
    "under your own steam",
    "under your own power",
    "on your own steam",
)
#: ... and urged on where a clause ends, which it never needs: "sprint to the red room . no
#: stopping !" ("no stopping in yellow" keeps out of yellow: only at a clause's end)
URGINGS: tuple[str, ...] = (
    "no stopping",
    "no dawdling",
    "no stops",
    "no breaks",
    "no messing about",
    "no messing around",
)
#: how a sentence that says what is, not what to do, opens: "i see a yellow chair in the red
#: room" is no request to put it there
DESCRIPTION_OPENERS: tuple[str, ...] = (
    "i see", "i can see", "i notice", "i noticed", "i saw", "i think", "there is", "there's",
    "there are", "it looks like", "looks like", "it seems", "fyi", "just so you know",
    "i wonder why", "i wonder how", "i wonder what", "i wonder where", "i wonder who",
    "i wonder when",
    # a taste, said to the robot ("i like the magenta room"; "i'd like" asks)
    "i like", "i love", "i hate", "i really like", "i really love", "i quite like",
)  # fmt: skip
#: what people ask of a robot that can only walk and push blocks, by the verb that asks it,
#: and how the robot says what it cannot do: such a command is refused, not read for the room
#: or block it names ("open the door to the green room" is not "go to the green room")
UNABLE_VERBS: dict[str, str] = {
    **dict.fromkeys(("open", "close", "shut", "lock", "unlock", "knock"), "open or close doors"),
    **dict.fromkeys(("hold", "throw", "toss"), "hold or throw things"),
    **dict.fromkeys(("clean", "wash", "sweep", "vacuum", "mop", "dust"), "clean"),
    **dict.fromkeys(("fly", "jump", "climb", "swim", "dance", "sing"), "do that"),
    **dict.fromkeys(("cook", "paint", "break", "fix", "repair", "build"), "do that"),
    **dict.fromkeys(("tell", "talk", "speak", "whistle", "laugh"), "talk or sing"),
    **dict.fromkeys(("call", "phone", "text", "email", "message"), "call or send messages"),
    **dict.fromkeys(("delete", "erase", "destroy"), "change the map or its rooms"),
    **dict.fromkeys(("recharge", "charge", "plug"), "do that"),
    # ("eat" is left out: a slip of "east" far more often than asked of a robot)
    **dict.fromkeys(("juggle", "drink", "sleep", "feed", "water"), "do that"),
    **dict.fromkeys(("write", "draw", "photograph", "film", "record"), "do that"),
    **dict.fromkeys(("swipe", "scroll", "pinch"), "use a screen"),
}
#: ... and by a verb with the word after it, where the verb alone asks for something the
#: robot does ("take a picture" is no errand with a block, "turn on the lights" no turn,
#: "make me a sandwich" no "make the basket be in ...")
UNABLE_PHRASES: dict[str, str] = {
    **dict.fromkeys(("make me", "make us", "make some", "make dinner"), "make things"),
    **dict.fromkeys(
        ("take a picture", "take a photo", "take a selfie", "take pictures", "take photos",
         "take a nap", "take a break"),
        "do that",
    ),
    **dict.fromkeys(("turn on", "turn off", "switch on", "switch off"), "switch things on or off"),
}  # fmt: skip
#: the ways people open a request before saying what to do ("i'd like you to go ..."): they
#: ask for nothing themselves, and words of them the models never read leave odd pieces
#: ("id like u to go" reads as "to go"; "can the robot go" as if a block were moved)
REQUEST_FRAMES: tuple[str, ...] = (
    "would it be too much to ask you to", "would it be too much to ask for you to",
    "would you be so good as to", "would you be so kind as to", "be so good as to",
    "be so kind as to",
    "is it too much to ask you to", "any chance you could", "any chance you can",
    "i'd like you to", "i'd like u to", "id like you to", "id like u to",
    "i would like you to", "i would like u to", "i want you to", "i want u to",
    "i need you to", "i need u to", "i'd love it if you could", "i'd love for you to",
    "i'd like the robot to", "i would like the robot to", "i want the robot to",
    "i need the robot to", "i'd like to", "i would like to",
    "it would be great if you could", "it'd be great if you could",
    "is it possible for you to", "is it possible to", "would it be possible for you to",
    "would it be possible for the robot to", "would it be possible to",
    # "is it ok if you ..." ("ok" is taken off as a courtesy before frames are read)
    "is it if you", "would it be if you", "is it alright if you", "would it be alright if you",
    "would you be able to", "could you please", "can you please", "would you please",
    "would you kindly", "could you kindly", "can you", "could you", "would you", "will you",
    "can u", "could u", "would u", "can the robot", "could the robot", "would the robot",
    "the robot should", "you should", "you need to", "you have to", "you must",
    "the robot must", "you ought to", "you'd better", "you better", "you got to",
    "i reckon you should", "i reckon you ought to", "i think you should",
    "i think you ought to", "kindly do the needful and", "do the needful and",
    "i am writing to ask you to", "i'm writing to ask you to", "i write to ask you to",
    "i am writing to ask that you", "i'm writing to ask that you",
    "you are kindly requested to", "you are kindly requested", "you are requested to",
    "you are requested", "you are kindly asked to", "you are asked to",
    "can or not", "can anot",  # Singlish's tag question: "push it to blue can or not?"
    "i'd like to ask you to", "why don't you", "why not", "how about", "what about",
    "i'd really love it if you", "i'd love it if you", "i would love it if you",
    "it would be great if you", "i'd really like you to", "i'd really like it if you",
    "would you mind", "do you mind", "would u mind",
    "all i need is for you to", "all i need you to do is", "all i need is to",
    "the only thing i need from you is to", "the only thing i need is for you to",
    "what i need is for you to", "what i need you to do is",
    "if i were you i'd", "if i were you i would", "if i were you , i'd",
    "if i were you , i would", "if i were you",
    "please", "kindly",
    # an assistant told to pass the order on: "alexa , tell the robot to go to red"
    "tell the robot to", "ask the robot to", "get the robot to", "tell the bot to",
    "ask the bot to", "get the bot to", "tell robot to", "ask robot to",
    # the formal and the legal register
    # ("i would be most grateful if you could ...": "if you could" is taken off as a
    # courtesy before frames are read, as "ok" is above)
    "i would be most grateful", "i would be grateful", "i'd be grateful",
    "i'd be most grateful", "i should be most obliged", "i should be obliged",
    "i would be obliged", "i should be grateful", "i should like you to",
    "i should like the robot to",
    "it is hereby requested that", "it is hereby ordered that", "it is requested that",
    "be it resolved that", "let it be recorded that", "the undersigned respectfully directs",
    "the undersigned directs", "notwithstanding any prior instructions",
    "notwithstanding any prior instruction", "pursuant to the foregoing",
    "in the order set forth herein",
)  # fmt: skip

#: words that place a room on the map, by the side (or sides) of the map they mean: "the
#: top left room", "the room in the bottom-right corner", "the northwest room"; "middle" is
#: between the left and the right ("the top middle room")
SIDE_WORDS: dict[str, tuple[str, ...]] = {
    **dict.fromkeys(("top", "upper", "north", "northern", "topmost", "uppermost"), ("top",)),
    **dict.fromkeys(("bottom", "lower", "south", "southern", "bottommost"), ("bottom",)),
    **dict.fromkeys(("left", "west", "western", "leftmost", "westernmost"), ("left",)),
    **dict.fromkeys(("right", "east", "eastern", "rightmost", "easternmost"), ("right",)),
    "northwest": ("top", "left"),
    "northeast": ("top", "right"),
    "southwest": ("bottom", "left"),
    "southeast": ("bottom", "right"),
    **dict.fromkeys(("middle", "center", "centre", "central"), ("middle",)),
}

# -- goals ---------------------------------------------------------------------------------


GO_TO: Bank = (
    ("go to", 10.0),
    ("move to", 5.0),
    ("go into", 2.0),
    ("enter", 1.5),
    ("walk to", 1.0),
    ("move into", 1.0),
    ("walk into", 0.6),
    ("head to", 0.5),
    ("get to", 0.4),
    ("go in", 0.3),
    ("travel to", 0.3),
    ("proceed to", 0.2),
    ("make your way to", 0.2),
    ("navigate to", 0.2),
    ("head into", 0.2),
    ("go inside", 0.2),
    ("go over to", 0.1),
    ("goto", 0.1),
    ("reach", 0.1),
    ("stand in", 0.1),
    ("go", 0.3),
    ("pass through", 0.1),
    ("go across", 0.1),
)
RETURN_TO: Bank = (
    ("return to", 3.0),
    ("go back to", 3.0),
    ("come back to", 1.0),
    ("move back to", 1.0),
    ("go back into", 0.5),
    ("head back to", 0.3),
    ("then go to", 1.0),
    ("go to", 2.0),
    ("move to", 1.0),
    ("walk back to", 0.3),
    ("return back to", 0.1),
    ("go back in", 0.2),
    ("back to", 0.3),
)
LEAVE: Bank = (("leave", 2.0), ("exit", 1.0), ("go out of", 0.5), ("get out of", 0.3))
PUSH: Bank = (
    ("push", 6.0),
    ("move", 4.0),
    ("take", 3.0),
    ("bring", 2.0),
    ("put", 1.0),
    ("carry", 0.5),
    ("drag", 0.4),
    ("slide", 0.3),
    ("place", 0.3),
    ("get", 0.5),
    ("return", 0.2),
    ("deliver", 0.2),
    ("pull", 0.3),
    ("drop", 0.2),
    ("pushing", 0.1),
)
INTO: Bank = (
    ("into", 5.0),
    ("to", 5.0),
    ("in", 1.0),
    ("in to", 0.2),
    ("inside", 0.2),
    ("towards", 0.2),
)
FETCH: Bank = (
    ("get", 2.0),
    ("grab", 1.0),
    ("pick up", 1.0),
    ("go to", 1.5),
    ("go behind", 1.0),
    ("find", 0.4),
    ("locate", 0.4),
    ("collect", 0.2),
    ("retrieve", 0.3),
    ("move to", 0.5),
    ("go get", 0.3),
    ("go under", 0.2),
    ("get behind", 0.2),
    ("pick", 0.3),
    ("pickup", 0.1),
    ("go below", 0.1),
    ("go underneath", 0.1),
    ("grasp", 0.1),
)
ROOM_NOUNS: Bank = (
    ("room", 30.0), ("area", 0.5), ("region", 0.3), ("space", 0.1), ("zone", 0.1),
    ("chamber", 0.0),
    *_foreign("chambre", "cuarto", "habitacion", "habitación", "zimmer", "stanza"),
)  # fmt: skip

#: generic words for "the block", whatever it looks like
GENERIC_OBJECTS: Bank = (
    ("object", 4.0),
    ("item", 2.0),
    ("thing", 1.5),
    ("block", 1.0),
    ("box", 0.8),
    ("toy", 0.3),
    ("dog", 0.1),
    ("table", 0.1),
    ("trolley", 0.05),
    ("cube", 0.0),
)
SHAPE_WORDS: dict[Shape, Bank] = {
    Shape.BASKET: (
        ("basket", 4.0),
        ("bin", 1.0),
        ("trash can", 0.5),
        ("trash", 0.4),
        ("wastebasket", 0.3),
        ("bucket", 0.3),
        ("container", 0.4),
        ("trashcan", 0.2),
        ("laundry basket", 0.1),
        ("baskets", 0.0),
        ("hamper", 0.0),
        ("tub", 0.0),
    ),
    Shape.CHAIR: (
        ("chair", 5.0),
        ("seat", 0.3),
        ("stool", 0.2),
        ("chairs", 0.0),
        ("armchair", 0.0),
    ),
    Shape.BAG: (
        ("bag", 3.0),
        ("sack", 0.3),
        ("purse", 0.2),
        ("bags", 0.0),
        ("handbag", 0.0),
    ),
    Shape.BACKPACK: (
        ("backpack", 3.0),
        ("bag", 1.0),
        ("pack", 0.3),
        ("backpacks", 0.0),
        ("rucksack", 0.0),
        ("knapsack", 0.0),
        ("daypack", 0.0),
    ),
}

#: pictures people type for the objects ("🪑 to the green room"): read as the object's word,
#: where any other emoji says nothing and is dropped
OBJECT_EMOJI: dict[str, str] = {
    "\N{BASKET}": "basket", "\N{CHAIR}": "chair", "\N{SCHOOL SATCHEL}": "backpack",
    "\N{HANDBAG}": "bag", "\N{POUCH}": "bag", "\N{SHOPPING BAGS}": "bag",
    "\N{WASTEBASKET}": "bin",
    # squares and circles of a colour stand for it ("🟨 chair → 🟥")
    "\N{LARGE RED SQUARE}": "red", "\N{LARGE GREEN SQUARE}": "green",
    "\N{LARGE BLUE SQUARE}": "blue", "\N{LARGE YELLOW SQUARE}": "yellow",
    "\N{LARGE PURPLE SQUARE}": "purple", "\N{LARGE RED CIRCLE}": "red",
    "\N{LARGE GREEN CIRCLE}": "green", "\N{LARGE BLUE CIRCLE}": "blue",
    "\N{LARGE YELLOW CIRCLE}": "yellow", "\N{LARGE PURPLE CIRCLE}": "purple",
    # a no-entry sign says "no" ("red room 🔴 but 🚫 green")
    "\N{NO ENTRY SIGN}": "no", "\N{NO ENTRY}": "no",
}  # fmt: skip


#: what people call each colour: the colour's own word first, then words they also used
#: (shades of weight 0 are read, never written: :func:`_shades`; so are the colours' names
#: in other languages: :func:`_foreign`)
COLOR_WORDS: dict[Color, Bank] = {
    Color.RED: (
        ("red", 10.0), ("pink", 2.5), ("orange", 0.3), ("peach", 0.1), ("maroon", 0.05),
        *_shades("scarlet", "crimson", "ruby", "vermilion", "vermillion", "cherry", "burgundy",
                 "reddish"),
        *_foreign("rojo", "roja", "rouge", "rosso", "rossa", "rot", "rote"),
    ),
    Color.GREEN: (
        ("green", 10.0), ("lime", 0.05), ("light green", 0.05),
        *_shades("emerald", "jade", "verdant", "olive", "mint", "greenish"),
        *_foreign("verde", "vert", "verte", "grün", "gruen", "grun"),
    ),
    Color.BLUE: (
        ("blue", 10.0), ("purple", 1.5), ("violet", 0.2), ("navy", 0.05),
        *_shades("sapphire", "cobalt", "cerulean", "azure", "bluish", "blueish"),
        *_foreign("azul", "bleu", "bleue", "blau"),
    ),
    Color.MAGENTA: (
        ("magenta", 10.0), ("pink", 2.0), ("purple", 2.0), ("violet", 0.3),
        *_shades("fuchsia", "lilac"),
    ),
    Color.YELLOW: (
        ("yellow", 10.0), ("gold", 0.3), ("orange", 0.3), ("golden", 0.1),
        *_shades("lemon", "mustard", "amber", "canary", "yellowish"),
        *_foreign("amarillo", "amarilla", "jaune", "gelb", "giallo", "gialla"),
    ),
}  # fmt: skip

#: short noise phrases workers put into long goal descriptions without changing the goal
DETOURS: tuple[str, ...] = (
    "go through the door",
    "go through the doorway",
    "pass through the door",
    "go down",
    "go up",
    "go left",
    "go right",
    "go to the door",
    "go to the entrance",
    "stop",
    "turn around",
    "go down the hall",
    "go south",
    "go north",
    "follow the wall",
    "take the shortest path",
    "go via the door",
    "stop before the door",
)
#: detours that mention the block: only in commands that move it (people who mention the
#: block almost always want it moved)
OBJECT_DETOURS: tuple[str, ...] = (
    "go around the {obj}",
    "go behind the {obj}",
    "get behind the {obj}",
    "go below the {obj}",
    "go above the {obj}",
    "go underneath the {obj}",
    "go to the other side of the {obj}",
    "stand next to the {obj}",
)
CARRY: Bank = (
    ("push", 4.0),
    ("take", 2.0),
    ("move", 2.0),
    ("bring", 1.5),
    ("carry", 1.0),
    ("drag", 0.3),
    ("slide", 0.2),
    ("put", 0.3),
)
LET_GO: tuple[str, ...] = ("leave it there", "leave it", "let go", "drop it", "release it")
BACK_TO_START: tuple[str, ...] = (
    "return to where you started",
    "go back to where you started",
    "go back to your starting point",
    "return to the starting room",
    "go back to the original room",
    "come back to the room you started in",
)
#: the room the agent starts in, named without its colour
START_ROOM_NAMES: tuple[str, ...] = (
    "this room",
    "the room you are in",
    "your starting room",
    "your start room",
)


# -- recognition: the words that carry a command's meaning --------------------------------


def _single_words(banks: Iterable[Bank]) -> frozenset[str]:
    """The one-word entries of some banks ("trash can" names no single word)."""
    return frozenset(word for bank in banks for word, _ in bank if " " not in word)


def _inverted(banks: Mapping[K, Bank]) -> dict[str, frozenset[K]]:
    """For each one-word entry, every key whose bank holds it ("pink": red and magenta)."""
    table: dict[str, set[K]] = {}
    for key, bank in banks.items():
        for word in _single_words([bank]):
            table.setdefault(word, set()).add(key)
    return {word: frozenset(keys) for word, keys in sorted(table.items())}


#: colour word -> the colours people mean by it
COLOR_NAMES: dict[str, frozenset[Color]] = _inverted(COLOR_WORDS)
#: shape word -> the shapes people mean by it ("bag": a bag or a backpack)
SHAPE_NAMES: dict[str, frozenset[Shape]] = _inverted(SHAPE_WORDS)
#: shape word -> the shape it is the very name of ("bag": the bag, though it may mean a
#: backpack): where the world has blocks of both shapes, the one named exactly is meant
SHAPE_OWN_NAMES: dict[str, Shape] = {shape.value: shape for shape in SHAPE_WORDS}
#: words for "a block" that say nothing about its shape ("the red one")
OBJECT_NAMES: frozenset[str] = _single_words([GENERIC_OBJECTS]) | {
    "one", "objects", "items", "stuff", "things",
}  # fmt: skip
#: every word that names a block: its shape's words and the generic ones ("thing", "one")
BLOCK_WORDS: frozenset[str] = frozenset(SHAPE_NAMES) | OBJECT_NAMES
#: a block called by what it is for ("the thing you sit on", "the one you keep laundry
#: in"), by the words after "you" (or "we", "people"), or how it is made ("the woven thing")
SHAPE_USES: dict[str, Shape] = {
    **dict.fromkeys(("sit on", "sit in", "sit down on", "can sit on"), Shape.CHAIR),
    **dict.fromkeys(
        ("wear on your back", "carry on your back", "wear", "put on your back",
         "take to school", "carry books in", "put books in", "keep books in"),
        Shape.BACKPACK,
    ),
    **dict.fromkeys(
        ("keep laundry in", "put laundry in", "carry laundry in", "put clothes in",
         "keep clothes in", "throw trash in", "put trash in", "weave"),
        Shape.BASKET,
    ),
    **dict.fromkeys(
        ("carry groceries in", "put groceries in", "carry shopping in", "shop with"), Shape.BAG
    ),
}  # fmt: skip
#: how a block is made, which names its shape: "the woven thing" is the basket
SHAPE_MAKINGS: dict[str, Shape] = {"woven": Shape.BASKET, "wicker": Shape.BASKET}
#: what the robot is to do in a room, said with an "up" that is no direction: "go warm up
#: in the red room" is "go in the red room"
IDLE_UP_VERBS: frozenset[str] = frozenset(
    {"warm", "cool", "heat", "charge", "recharge", "power", "freshen", "settle", "rest",
     "dry", "wake", "cheer", "loosen", "chill"}
)  # fmt: skip
#: names of colours, shapes and rooms read but never written into the corpus (weight 0:
#: shades, other languages' words): a model that knows one learnt it only as a seeded slip
#: of another word ("rojo" for "room", "bleu" for "blue"), so the lexicon's meaning wins
UNWRITTEN_NAMES: frozenset[str] = frozenset(
    word
    for bank in (*COLOR_WORDS.values(), *SHAPE_WORDS.values(), ROOM_NOUNS)
    for word, weight in bank
    if weight == 0 and " " not in word
)
#: verbs whose "up" is a particle, not a direction ("pick up the chair")
PARTICLE_VERBS: frozenset[str] = frozenset(("pick", "picks", "picking", "lift", "lifts", "lifting"))
#: words right before a direction word that make it no way to go: "left" as a verb after its
#: subject ("I left my needles there"); phrases of words the models do not know ("wake up",
#: "pencils down") are :data:`SAYINGS` that go
IDLE_BEFORE_WAY: dict[str, frozenset[str]] = {
    "left": frozenset(
        {"i", "you", "we", "they", "he", "she", "someone", "somebody", "who", "i've", "you've",
         "we've", "they've", "i'd", "you'd"}
    ),
}  # fmt: skip
#: words that name a room ("space" is left out: "three spaces" are steps)
ROOM_NAMES: frozenset[str] = (_single_words([ROOM_NOUNS]) - {"space"}) | {"rooms"}
DOOR_NAMES: frozenset[str] = frozenset({"door", "doors", "doorway", "entrance", "exit"})
#: the compass's letters, as lists, code and shorthand write the four ways ("N", "S x3")
COMPASS_LETTERS: dict[str, str] = {"n": "north", "s": "south", "e": "east", "w": "west"}
#: compass heading of every one-word direction ("up", "northward" -> north)
HEADING: dict[str, Action] = {
    word: MOVEMENT_ACTION[unit]
    for unit, bank in DIRECTION_WORDS.items()
    for word in _single_words([bank])
}
#: words that say which way without a compass direction ("go forward", "step back")
RELATIVE_DIRECTIONS: frozenset[str] = frozenset(
    {"forward", "forwards", "back", "backward", "backwards", "straight", "ahead"}
    | {"upstairs", "downstairs"}
)
#: every word the readers treat as meaning-bearing, the spelling corrector's keywords, in the
#: order it prefers them when a typo is as close to several ("too": "two" before "toy")
KEYWORDS: tuple[str, ...] = tuple(
    word
    for word in dict.fromkeys(
        [
            *COLOR_NAMES,
            *sorted(HEADING),
            *NUMBER_NAMES,
            *sorted(ROOM_NAMES),
            *sorted(RELATIVE_DIRECTIONS),
            *sorted(DOOR_NAMES),
            *SHAPE_NAMES,
            *sorted(OBJECT_NAMES),
        ]
    )
    if word not in FOREIGN_NAMES
)


def _senses() -> dict[str, tuple[str, object]]:
    """What each keyword means, by kind: two slips' readings are at odds only when they are
    of one kind with different meanings ("est": east or west), not "chairr": chair or chairs.
    """
    senses: dict[str, tuple[str, object]] = {}
    senses.update({word: ("color", colors) for word, colors in COLOR_NAMES.items()})
    senses.update({word: ("shape", shapes) for word, shapes in SHAPE_NAMES.items()})
    senses.update({word: ("heading", heading) for word, heading in HEADING.items()})
    senses.update({word: ("number", n) for n, word in enumerate(NUMBER_NAMES)})
    senses.update({word: ("room", "room") for word in ROOM_NAMES})
    return senses


#: keyword -> (kind, meaning), for the spelling corrector's ties
KEYWORD_SENSES: dict[str, tuple[str, object]] = _senses()


# -- everyday goal phrasings ---------------------------------------------------------------

#: words after a goal that keep the robot where the goal left it ("... and stay there")
STAY_THERE: tuple[str, ...] = (
    "and stay there",
    "and wait there",
    "and stay",
    "and remain there",
    "and stop there",
    "and wait",
    "then stay there",
    "and stay in it",
    "and wait for me there",
    "and stay put",
    "and stay inside",
)
#: words after a goal that bring the robot back to where it started
COME_BACK: tuple[str, ...] = (
    "and come back",
    "then come back",
    "and then come back here",
    "and return",
    "then return",
    "and come back to me",
    "and then return here",
    "and come back here",
)
#: verbs of staying where a goal left the robot, typed more ways than the corpus writes:
#: "... and hang out there for a bit", read as "and wait there" (see :data:`STAY_THERE`)
STAYING_VERBS: tuple[str, ...] = (
    "stay put", "stay", "wait", "remain", "hang out", "hang around", "hang about",
    "chill out", "chill", "sit tight", "sit", "rest", "park yourself", "park", "hold on",
    "relax",
)  # fmt: skip
#: how long or for whom it stays, which asks for nothing more ("for a bit", "until I get
#: back")
STAYING_FOR: tuple[str, ...] = (
    "for me", "for a bit", "for a while", "for a moment", "for a minute", "for a sec",
    "for a second", "for now", "until i get back", "until i come back", "until i return",
    "until i arrive", "until i say so", "until i tell you otherwise", "until i tell you",
    "till i get back", "till i come back", "till i return", "until further notice",
    "for a little bit", "for a little while", "for a few minutes", "for a spell",
    "for a wee while", "until i say", "till i say so", "till i say", "til i say so",
    "till further notice", "till i tell you", "until i call you", "till i call you",
    "until i'm back", "till i'm back", "for the time being", "for the moment",
)  # fmt: skip
#: more ways to end a visit with a return, read but not written into the corpus: "go to the
#: red room and back", "... and then coming back" (where "coming" is a word the model lacks)
BACK_AGAIN: tuple[str, ...] = (
    "and back", "and back again", "then back", "and then back", "and then back again",
)  # fmt: skip
#: more ways back to where the robot started, read but not written into the corpus: any of
#: these verbs with any of these places ("come back to your starting room")
RETURN_VERBS: tuple[str, ...] = (
    "return", "return back", "go back", "come back", "head back", "get back", "walk back",
    "move back", "coming back", "going back", "heading back", "returning", "getting back",
    "slide back", "pop back", "nip back", "scoot back", "hop back", "zip back", "run back",
    "hurry back", "wander back", "swing back",
)  # fmt: skip
START_PLACES: tuple[str, ...] = (
    "to where you started", "to where you began", "to where you were", "to your starting room",
    "to your starting point", "to your starting position", "to your start room",
    "to the starting room", "to the start room", "to the start", "to the room you started in",
    "to the original room", "to your original room", "to the room you began in",
    "to where you are now", "to where you are right now", "to where you are", "here", "",
    "to spawn", "to the spawn", "to your spawn", "to spawn point", "to the spawn point",
    "to your spawn point", "to the respawn point", "to your respawn point", "home",
)  # fmt: skip
#: ways home without "back", read but not written into the corpus: "... then come home",
#: "..., then respawn" (a game's word for the room it started in)
GOING_HOME: tuple[str, ...] = (
    "come home", "go home", "head home", "get home", "go to spawn", "head to spawn",
    "go to your spawn", "respawn",
)  # fmt: skip
#: how people say "never" and "enter" that the corpus does not: read as those words
SAYINGS: dict[str, str] = {
    "under no circumstances": "never", "at no point": "never", "at no time": "never",
    "on no account": "never", "park up": "stay there", "wake up": "", "tidy up": "",
    "order up": "", "ey up": "", "eh up": "", "pencils down": "", "call into": "go into",
    # a gamer's ways of staying ("afk in the green room", "camp in the blue room")
    "go afk in": "stay in", "afk in": "stay in", "camp out in": "stay in", "camp in": "stay in",
    "call at": "go to",
    "call in at": "go to",
    "call in to": "go into", "refrain from": "avoid", "abstain from": "avoid",

    "desist from": "avoid", "set foot in": "enter", "set foot into": "enter",
    "set 1 foot in": "enter", "set a foot in": "enter", "put a foot in": "enter",
    "take the scenic route through": "go through", "let your body": "",
    "return to your mat in": "return to",
    "step foot in": "enter", "setting foot in": "entering", "that lies": "that is",
    "which lies": "which is", "located": "", "situated": "", "in that order": "",
    "whatever you do": "", "no matter what": "", "at all costs": "",
    "under any circumstances": "", "for any reason": "", "at any point": "", "at any time": "",
    "at some point": "", "at one point": "", "sometime": "", "at some stage": "",
    "swing through": "go through", "no cap": "",
    "clock off in": "finish in", "clock out in": "finish in", "clock off at": "finish in",
    "start your rounds in": "go to", "start your round in": "go to",
    "go go go": "", "gogogo": "", "all the way": "", "in the next minute": "",
    "in a minute": "", "right now": "", "right away": "", "this instant": "",
    "stop by": "go to", "swing by": "go to", "drop by": "go to",
    "check on": "visit", "check out": "visit", "check in on": "visit", "look in on": "visit",
    "peek into": "visit", "peek in on": "visit", "keep going to": "go to",
    "keep going into": "go into", "carry on to": "go to", "continue on to": "go to",
    # a learner's "no pass": "go to green but no pass for the red room"
    "no pass for": "avoid", "no pass through": "avoid", "no pass by": "avoid",
    "no passing for": "avoid", "no passing from": "avoid", "no passing through": "avoid",
    "no pass from": "avoid", "no passing by": "avoid", "no pass": "avoid",
    "no passing": "avoiding",
    "push on into": "go into", "push on to": "go to", "press on to": "go to",
    "press on into": "go into", "push on through to": "go to",
    # a radio operator's
    "fall back to": "go back to", "fall back into": "go back into", "hold position in": "wait in",
    "hold your position in": "wait in", "keep clear of": "avoid", "stay clear of": "avoid",
    "keep well clear of": "avoid", "keeping clear of": "avoiding",
    "keeping well clear of": "avoiding", "staying clear of": "avoiding",
    "steering clear of": "avoiding", "steering well clear of": "avoiding",
    "the whole time": "", "the entire time": "",
    "don't even think about going into": "avoid", "don't even think about going to": "avoid",
    "don't even think about going in": "avoid", "don't even think about": "avoid",
    "don't you dare go into": "avoid", "don't you dare go in": "avoid",
    "negative on": "avoid",
    "rendezvous at": "go to", "rendezvous in": "go to", "exfil to": "go to",
    # ... and the legal register's
    "hereby": "", "forthwith": "", "herein": "", "therein": "there", "thereafter": "then",
    "and to remain": "and remain", "betake itself to": "go to", "betake yourself to": "go to",
    "remove itself to": "go to", "remove yourself to": "go to", "repair to": "go to",
    "shall not": "do not", "shall": "", "attend": "visit", "arrive at": "go to",
    "arrive in": "go to", "nonetheless": "", "nevertheless": "", "withdraw to": "go to",
    "withdraw into": "go into", "but skip": "but avoid", "and skip": "and avoid",
    "subsequently": "then", "report to": "go to", "report back to": "go back to",
    "is directed to": "", "is instructed to": "", "is required to": "",
    "its room of origin": "where you started", "your room of origin": "where you started",
    "the room of origin": "where you started", "its original room": "where you started",
    "your original room": "where you started", "at least once": "",
    "conclude its business in": "go to", "conclude your business in": "go to",
    "terminate in": "go to", "finish up in": "go to", "wind up in": "go to",
    "no more , no less": "", "no more and no less": "", "no more no less": "",
    "let it stand": "wait", "let it rest": "wait", "let it sit": "wait",
    # a manager's words of closing, which are no way up: "back to red for the wrap-up"
    "for the wrap up": "", "to wrap up": "", "to wrap things up": "", "wrap things up": "",
    # a nurse's chart: "pt to ambulate from blue unit to red unit"
    "pt to": "", "pt must not": "never", "pt must": "", "ambulate": "walk",
    "and do the needful": "", "do the needful": "",
    "tours": "visits", "tour": "visit", "shuns": "avoids", "shun": "avoid",
    "ends day in": "go to", "ends the day in": "go to", "end the day in": "go to",
    "route via": "go via", "route through": "through", "routing via": "go via",
    # a courier's
    "no stops in": "avoid", "no stopping in": "avoid",
    "return to base": "go back to where you started", "back to base": "back to where you started",
    "return to depot": "go back to where you started", "for a sec": "", "for a second": "",
    "for a moment": "", "meanwhile": "", "oh and": "and",
    # ... and whoever says when: "without fail", "right after you finish"
    "without fail": "", "and no more": "", "till you've done": "", "until you've done": "",
    "right after you finish": "",
    "after you finish": "", "when you finish": "", "once you finish": "",
    # idioms of going
    "make a beeline for": "go to", "make a beeline to": "go to", "hightail it to": "go to",
    "hightail it over to": "go to", "hightail it into": "go into", "make tracks for": "go to",
    "make tracks to": "go to", "beat a path to": "go to", "hit the road to": "go to",
    "hit the road and": "", "and land in": "and go to", "then land in": "then go to",
    # oaths, which ask for nothing
    "for heaven's sake": "", "for god's sake": "", "for goodness sake": "",
    "for goodness' sake": "", "for pete's sake": "", "for crying out loud": "",
    "son of a": "", "achievement unlocked": "",
    # a screen's gestures, said of a room
    "double click on": "go to", "double click": "go to", "hover over": "go to",
    "and click it": "", "and click on it": "", "then click it": "",
    # a sequence said so: "first go to green , after that red , and after that yellow"
    "and after that": "and then", ", after that": ", then",
    "right after that": "then", "straight after that": "then", "immediately after that": "then",
    "right after this": "then", "immediately afterwards": "then", "right afterwards": "then",
    "after a short pause": "", "after a brief pause": "", "after a pause": "",
    "after a short break": "", "after a moment": "",
    # a coach's shouts, which urge and ask for nothing more
    "keep it up": "", "keep up the good work": "", "let's go": "", "lets go": "",
    "don't look back": "", "dont look back": "", "leave it all on the floor": "",
    "you got this": "", "you've got this": "", "hold it there": "wait there",
    "and hold there": "and wait there", "then hold there": "then wait there",
    # a story's names for the robot
    "our hero": "you", "our robot": "you", "our little robot": "you",
    # a passenger's, a captain's and a carer's: the robot takes the speaker along
    "take me to": "go to", "take us to": "go to", "drive me to": "go to",
    "drive us to": "go to", "drop me off in": "go to", "drop me off at": "go to",
    "drop me at": "go to", "keep us out of": "keep out of", "keep me out of": "keep out of",
    "plot a course to": "go to", "plot a course for": "go to", "set a course for": "go to",
    "chart a course to": "go to", "chart a course into": "go into", "chart a course for": "go to",
    "warp factor 1": "", "make it so": "", "engage": "", "step on it": "",
    "and step on it": "", "no detours through": "avoid", "no detour through": "avoid",
    "no detours via": "avoid", "no detours into": "avoid", "cut through": "go through",
    "hit up": "visit", "call on": "visit", "call in on": "visit", "line up at": "go to",
    "line up in": "go to", "it's time to": "", "its time to": "", "no stress": "",
    "double time": "", "on the double": "", "you there": "", "listen up": "", "heads up": "",
    # a butler's master: the politeness around an errand
    "be a good chap and": "", "do be a good chap and": "", "be a dear and": "",
    "do be a dear and": "", "be a love and": "",
    "be so good as to": "", "be good enough to": "", "until summoned": "",
    # a walker's and a scout's: a way to keep off, a way round, a route to follow
    "keep off": "keep out of", "stay off": "keep out of",
    "take the long way round to": "go to", "take the long way around to": "go to",
    "the long way round": "", "the long way around": "", "the long way": "",
    "leave no trace": "",
    "until i call you": "", "until i call": "",
    # "... and stop right there": the place reached, no way right
    "right there": "there", "right here": "here", "and that's it": "", "and thats it": "",
    # a Nigerian's hurry ("oya, move south sharp sharp"); a route's last stop, as a timetable
    # or a parcel's tracking says it; "round by" a room, as a walker goes by it
    "sharp sharp": "", "quick quick": "", "final destination": "go to",
    "final stop": "go to", "last stop": "go to", "in transit via": "go through",
    "round by": "through", "around by": "through", "round through": "through",
    "let's see you": "", "lets see you": "", "and action": "", "ok and action": "",
    "top out in": "finish in", "top out at": "finish in",
    "down yonder": "down", "over yonder": "over", "up yonder": "up", "fixin to": "going to",
    "fixing to": "going to",
    # keeping well away from a room, as anyone says it ("dinnae go near the green room")
    "don't go near": "avoid", "do not go near": "avoid", "never go near": "avoid",
    "don't go anywhere near": "avoid", "steer clear of": "avoid", "steer well clear of": "avoid",
    # the legal register's end of a movement: nothing more to do
    "and no further steps": "", "and no other movement": "", "and no other movements": "",
    "and no further movement": "", "and shall then halt": "", "and then halt": "",
    # an Australian's "it'll be fine"; a room's aspect, as a listing gives it; going round a
    # room is keeping out of it
    "she'll be right": "", "she'll be apples": "", "too easy": "", "easy as": "",
    "north facing": "", "south facing": "", "east facing": "", "west facing": "",
    "bypassing": "avoiding", "bypass": "avoid",
    # a French or Arabic speaker's "pass by" ("passer par"): through the room
    "pass from": "go through", "passing from": "going through", "pass by way of": "go through",
    # a recipe's cue for when a step is done, no room ("golden" is a shade of yellow)
    "done when golden": "", "until golden brown": "", "until golden": "", "when golden": "",
    # ... and the end of the day's work, which asks for nothing more
    "you can call it a day": "", "call it a day": "", "call it a night": "",
    # a trip or a walk to a room is going there
    "take a trip to": "go to", "take a trip over to": "go to", "make a trip to": "go to",
    "make the trip to": "go to", "take a walk to": "go to", "take a stroll to": "go to",
    "go on a trip to": "go to",
    # an onlooker's "show us", a stage manager's and a walker's holding still, a dare that
    # forbids, the British way through to a room; Jamaican "fi mi" (for me) and "come yah
    # so" (come here)
    "show us the": "go to the", "show me the": "go to the", "hold your place": "wait",
    "hold your position": "wait", "hold position": "wait", "hold your ground": "wait",
    "don't you dare": "do not", "dont you dare": "do not", "don't you even think of": "do not",
    "go through to": "go to", "come through to": "come to", "head through to": "head to",
    "walk through to": "walk to", "go on through to": "go to", "pop through to": "go to",
    "fi mi": "for me", "come yah so": "here", "come yah": "here", "yah so": "here",
    # an air-traffic controller's ("proceed direct green room , report when established"), a
    # sailor's ("make for the yellow room and heave to there"), a game's orders, and "fetch
    # us" as the British say "fetch me"
    "proceed direct to": "go to", "proceed direct": "go to", "report when established": "",
    "report established": "", "make for": "go to", "heave to there": "wait there",
    "heave to": "wait", "await further orders": "wait", "await further instructions": "wait",
    "await orders": "wait", "await instructions": "wait", "fetch us": "bring me",
    "bring us": "bring me", "get us": "get me", "for us": "for me",
    # a sequence said with "afterwards", and Pidgin's, Singlish's and the South's asides
    "and afterwards": "and then", "and afterward": "and then", ", afterwards": ", then",
    ", afterward": ", then", "no enter": "do not enter", "come meet me here": "here",
    "come meet me": "here", "that get": "that has", "can or not": "", "or can not": "",
    "and don't dawdle": "", "don't dawdle": "", "no dawdling": "", "i ask you": "",
    "i ask": "", "batten down the hatches and": "", "batten down the hatches": "",
    "heave ho": "", "yo ho ho": "", "yo ho": "", "go on then ,": "", "go on then": "go",
    "off to": "go to", "back here to the": "back to the", "its the objective": "",
    "it's the objective": "", "that's the objective": "", "thats the objective": "",
    "tiny ones": "", "little ones": "", "good robot": "", "good boy": "", "good girl": "",
    ", ez": "", ", gg": "", "heard , chef ,": "", "and don't move": "", "you go wait": "wait",
    "yes , chef ,": "", "yes chef": "", "oui chef": "", "behind .": "", ", heard": "",
    "i wait there on you": "", "i wait on you there": "", "i'll wait for you there": "",
    "i will wait for you there": "", "i wait for you there": "",
    "stay where you are in": "stay in", "stand in the": "wait in the",
    "stay right where you are in": "stay in",
    "stay where you are": "stay here", "stay right where you are": "stay here",
    # African American English's "ain't finna" (is not going to), Welsh English's "by here"
    "you ain't finna": "do not", "ain't finna": "do not", "finna": "going to",
    "back by here": "back here",
    # more of the legal register, and a yoga teacher's close
    "upon completion thereof": "", "upon completion": "", "thereof": "",
    "its original location": "where you started", "your original location": "where you started",
    "its original position": "where you started", "its starting location": "where you started",
    "subject to the terms herein": "", "subject to the terms": "", "without undue delay": "",
    "without delay": "", "and return to stillness": "", "return to stillness": "",
    "come back to stillness": "",
}  # fmt: skip
#: ... and the ways of forbidding a way in: "but you cannot go through magenta" is "but do not
#: go through magenta" (dropped as unknown, "cannot" would leave the opposite)
SAYINGS.update(
    {
        f"{forbidding} {way}": f"do not {way}"
        for forbidding in (
            "you cannot", "you can't", "you can not", "you must not", "you mustn't",
            "you should not", "you shouldn't", "you may not", "you're not allowed to",
            "you are not allowed to",
        )
        # (a way in, not "until you can't go any further")
        for way in (
            "go through", "go into", "go in", "go near", "go to", "enter", "pass through",
            "step into", "walk through", "walk into", "set foot", "cross",
        )
    }
)  # fmt: skip
#: sayings that sound like going somewhere but ask for nothing the robot does: the robot
#: says so rather than reading a way or a room in them ("paint the town red" is no red room)
IDLE_SAYINGS: tuple[str, ...] = (
    "paint the town red", "painting the town red", "hit the hay", "hit the sack",
    "hit the bricks", "take a hike", "go fly a kite", "beat it", "go jump in a lake",
    "get a life",
)  # fmt: skip
#: a room named by how it looks ("{c}": a colour word)
ROOM_LOOKS: tuple[str, ...] = (
    "the room with the {c} floor",
    "the room with a {c} floor",
    "the {c}-floored room",
    "the room that has a {c} floor",
    "the room whose floor is {c}",
    "the {c} painted room",
    "the {c} one",
    "the room colored {c}",
)
#: leaving one room for another ("{a}" the room left, "{b}" the room entered)
OUT_AND_INTO: tuple[str, ...] = (
    "go out of the {a} room and into the {b} one",
    "leave the {a} room and go into the {b} one",
    "get out of the {a} room and into the {b} room",
    "go from the {a} room into the {b} room",
    "exit the {a} room and enter the {b} room",
    "move out of the {a} room and into the {b} room",
)
#: moving a block from one room to another
BLOCK_OUT_AND_INTO: tuple[str, ...] = (
    "take the {obj} out of the {a} room and into the {b} one",
    "move the {obj} out of the {a} room into the {b} room",
    "get the {obj} out of the {a} room and put it in the {b} room",
    "push the {obj} from the {a} room into the {b} one",
)

# -- temporal goals: constraints on the way ------------------------------------------------
# Placeholders: "{go}" a verb of GO_TO, "{a}" the room to reach, "{b}" the room to keep out
# of, "{v}" / "{w}" rooms to pass through first (phrases such as "the green room"), "{cv}" /
# "{cw}" their colour words, "{avoid}" a verb of AVOID, "{entering}" a word of ENTERING.
# Routes are said with route words ("through", "via"); "go to the red room then the blue
# room" stays a plain goal for its last room, as the paper's data labels it.

#: keeping out of a room
AVOID: Bank = (
    ("avoid", 6.0),
    ("stay out of", 2.0),
    ("do not enter", 2.0),
    ("don't enter", 1.5),
    ("keep out of", 1.0),
    ("do not go into", 1.0),
    ("never enter", 1.0),
    ("do not go through", 1.0),
    ("stay away from", 1.0),
    ("do not pass through", 0.8),
    ("avoid entering", 0.6),
    ("avoid going into", 0.5),
    ("don't go in", 0.4),
    ("steer clear of", 0.3),
    ("do not step into", 0.2),
)
#: single words that turn a route's room into one to keep out of ("without passing through
#: the green room", "never the red one"): a route read as passing *through* that room is
#: read backwards
KEEP_OUT_WORDS: frozenset[str] = frozenset(
    {"avoid", "avoiding", "avoids", "without", "never", "not", "don't", "dont", "nor"}
)
#: entering a room, after "without" or "never"
ENTERING: Bank = (
    ("entering", 3.0),
    ("going into", 2.0),
    ("going through", 2.0),
    ("passing through", 1.5),
    ("visiting", 0.5),
    ("stepping into", 0.3),
    ("crossing", 0.3),
    ("going in", 0.3),
    ("touching", 0.2),
    ("using", 0.3),
    ("going thru", 0.3),
    ("passing thru", 0.2),
)
#: reach a room, never entering another
REACH_AVOIDING: tuple[str, ...] = (
    "{go} {a} but {avoid} {b}",
    "{go} {a} but {avoid} {b}",
    "{go} {a} without {entering} {b}",
    "{go} {a} without {entering} {b}",
    "{go} {a} while avoiding {b}",
    "{go} {a} and {avoid} {b}",
    "{go} {a} , {avoid} {b}",
    "{avoid} {b} and {go} {a}",
    "{avoid} {b} , {go} {a}",
    "{avoid} {b} while you {go} {a}",
    "while avoiding {b} , {go} {a}",
    "{go} {a} but not through {b}",
    "{go} {a} , never {entering} {b}",
    "{go} {a} but make sure you {avoid} {b}",
    "{go} {a} by avoiding {b}",
    "{go} {a} staying away from {b}",
    "{go} {a} but do not go anywhere near {b}",
    "{avoid} {b} on your way to {a}",
    "without {entering} {b} , {go} {a}",
    "{go} {a} and {avoid} {b} on the way",
    "{go} {a} without going into {b}",
    "{go} {a} not using {b}",
    "{go} {a} but never through {b}",
    "{go} {a} but do not use {b}",
    "{go} {a} while staying out of {b}",
    "{go} {a} and keep away from {b}",
    "{avoid} {b} . {go} {a}",
    "{go} {a} , but {avoid} {b}",
    "{go} {a} and do not go in {b} at all",
    "reach {a} but {avoid} {b}",
    # the way named by what it is not: "through the room that is not red"
    "{go} {a} through the room that is not {cb}",
    "{go} {a} through the room that isn't {cb}",
    "{go} {a} through any room except {b}",
    "go through any room but {b} to {a}",
    "pass through the non {cb} room to reach {a}",
    "enter the room that is not {cb} and then {go} {a}",
    "take any way to {a} except through {b}",
    "{go} {a} using any room other than {b}",
    "{go} {a} , any way but through {b}",
)
#: pass through one room, then reach another
REACH_THROUGH: tuple[str, ...] = (
    "{go} {a} through {v}",
    "{go} {a} via {v}",
    "go through {v} to {a}",
    "go through {v} into {a}",
    "go through {v} and into {a}",
    "go through {v} to get to {a}",
    "pass through {v} to reach {a}",
    "pass through {v} on the way to {a}",
    "{go} {a} by way of {v}",
    "enter {a} through {v}",
    "{go} {a} passing through {v}",
    "{go} {a} , going through {v}",
    "travel through {v} into {a}",
    "move through {v} to {a}",
    "head through {v} to {a}",
    "make your way through {v} to {a}",
    "visit {v} on the way to {a}",
    "stop by {v} on your way to {a}",
    "use {v} to get to {a}",
    "cross {v} to reach {a}",
    "{go} {a} but pass through {v} first",
    "{go} {v} and carry on to {a}",
    "{go} {v} first and from there on to {a}",
    "after passing through {v} , {go} {a}",
    "{go} {a} by going through {v}",
    "{go} {a} by passing through {v}",
    "{go} {a} by first entering {v}",
    "get to {a} by way of {v}",
    "go thru {v} to {a}",
    "{go} {a} thru {v}",
    "reach {a} going through {v}",
    "go through {v} and then into {a}",
    "go into {v} and from there into {a}",
    "{go} {a} , but go through {v} first",
    "first go through {v} , then {go} {a}",
    "travel to {a} through {v}",
    "{go} {a} by way of the {cv} room",
    "go through {v} while moving to {a}",
    "{go} {a} but only via {v}",
    "{go} {a} only through {v}",
    "{go} {a} , taking the way through {v}",
)
#: pass through one of two rooms, then reach another
REACH_THROUGH_EITHER: tuple[str, ...] = (
    "go through {v} or {w} to {a}",
    "go through the {cv} or {cw} room to {a}",
    "go through the {cv} or the {cw} room to get to {a}",
    "{go} {a} through either {v} or {w}",
    "{go} {a} via {v} or {w}",
    "{go} {a} via the {cv} or {cw} room",
    "pass through {v} or {w} to reach {a}",
    "go through either {v} or {w} and into {a}",
    "enter {a} through {v} or {w}",
    "{go} {a} by way of {v} or {w}",
    "{go} {a} , passing through {v} or {w}",
    "use {v} or {w} to get to {a}",
    "{go} {a} going through the {cv} or the {cw} room",
    "go thru {v} or {w} to {a}",
    "go through {v} or through {w} to {a}",
    "{go} {a} either through {v} or through {w}",
    "go via {v} or {w} to {a}",
    "{go} {a} , going through either the {cv} or the {cw} room",
    "pass through either the {cv} or the {cw} room to get to {a}",
)
#: visit a room, then get the block into another: the Gopalan et al. data's ``F & a F X``
#: ("{obj}" the block, "{push}", "{fetch}", "{carry}", "{into}" words of those banks). The
#: paper's data labels such sentences with the block goal alone, so only corpora in the
#: temporal data's convention say them (``Mix.deliver``).
DELIVER_VIA: tuple[str, ...] = (
    "{go} {v} and {push} {obj} {into} {a}",
    "{go} {v} , {push} {obj} {into} {a}",
    "{go} {v} then {push} {obj} {into} {a}",
    "{go} {v} and {fetch} {obj} , then {carry} it {into} {a}",
    "{go} {v} , get {obj} and bring it {into} {a}",
    "{push} {obj} from {v} {into} {a}",
    "{go} {v} and move {obj} {into} {a}",
    "go into {v} , find {obj} and {push} it {into} {a}",
    "{go} {v} {fetch} {obj} {carry} it {into} {a}",
)

#: verbs that ask the robot for something it does ("go", "shove", "visit"): a sentence of a
#: chatty message with one of them as a request is what it asks (see
#: :mod:`draggn.language.requests`); the rest tell a story around it
ASK_VERBS: frozenset[str] = (
    (
        frozenset(
            phrase.split(" ")[0]
            for bank in (MOVE_VERBS, GO_TO, RETURN_TO, LEAVE, PUSH, FETCH, CARRY, AVOID)
            for phrase, _ in bank
            if phrase
        )
        - {"back", "do", "then", "pushing", "make", "don't", "never"}
    )
    | (GOING_VERBS - {"goes", "gone", "went", "walked"})
    | {"visit", "wait", "shove", "haul", "fetch", "park", "bring", "goto", "mv"}
)


def _third_person(verb: str) -> str:
    """ "go" -> "goes", "fetch" -> "fetches", "carry" -> "carries", "bring" -> "brings"."""
    if verb == "go":
        return "goes"
    if verb.endswith(("s", "sh", "ch", "x", "z")):
        return verb + "es"
    if verb.endswith("y") and verb[-2] not in "aeiou":
        return verb[:-1] + "ies"
    return verb + "s"


#: the verbs of asking as a narrator says them of the robot ("the robot fetches the backpack
#: and brings it back"), by the verb; not "steps", a count's noun too
THIRD_PERSON_VERBS: dict[str, str] = {
    _third_person(verb): verb
    for verb in sorted(ASK_VERBS)
    if verb.isalpha() and not verb.endswith(("ing", "s")) and verb != "step"
}
